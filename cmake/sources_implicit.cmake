# Sources of implicit surfaces (expressions, interval root finding, Gaussian blobs, molecules),
# relative to the project root: RAYCAST_IMPLICIT_SOURCES go into the library,
# RAYCAST_IMPLICIT_TESTS into raycast_tests.
set(RAYCAST_IMPLICIT_SOURCES
  src/geometry/expr.cpp
  src/geometry/implicit.cpp
  src/geometry/blob.cpp
  src/scene/elements.cpp
  src/scene/load_molecule.cpp
)
set(RAYCAST_IMPLICIT_TESTS
  tests/expr_test.cpp
  tests/implicit_test.cpp
  tests/blob_test.cpp
  tests/molecule_test.cpp
  tests/molecule_surface_test.cpp
)
set(RAYCAST_IMPLICIT_BENCH bench/implicit_bench.cpp)  # bench/*.cpp files, each its own Google Benchmark executable
