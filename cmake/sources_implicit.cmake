# Sources of implicit surfaces (expressions, interval root finding, Gaussian blobs, molecules),
# relative to the project root: RAYCAST_IMPLICIT_SOURCES go into the library,
# RAYCAST_IMPLICIT_TESTS into raycast_tests.
set(RAYCAST_IMPLICIT_SOURCES
  src/geometry/expr.cpp
  src/geometry/implicit.cpp
  src/geometry/blob_terms.cpp
  src/accel/blob_accel.cpp
  src/scene/blocks/blob.cpp
  src/scene/blocks/implicit.cpp
  src/scene/elements.cpp
  src/scene/load_molecule.cpp
  src/scene/load_structure.cpp
  src/scene/molecule_palette.cpp
)
set(RAYCAST_IMPLICIT_TESTS
  tests/expr_test.cpp
  tests/implicit_test.cpp
  tests/blob_test.cpp
  tests/molecule_test.cpp
  tests/molecule_surface_test.cpp
  tests/structure_test.cpp
)
set(RAYCAST_IMPLICIT_BENCH bench/implicit_bench.cpp)  # bench/*.cpp files, each its own Google Benchmark executable

# gemmi reads PDB and mmCIF (src/scene/load_structure.cpp). Debian's gemmi-dev is header-only and
# declares no dependencies: its CIF parser needs PEGTL (tao-pegtl-dev) and its headers zlib,
# which also inflates .gz molecule files (src/scene/load_molecule.cpp).
find_path(GEMMI_INCLUDE_DIR gemmi/mmcif.hpp REQUIRED)
find_path(PEGTL_INCLUDE_DIR tao/pegtl.hpp REQUIRED)
find_package(ZLIB REQUIRED)
function(raycast_implicit_link)
  target_include_directories(raycast SYSTEM PRIVATE ${GEMMI_INCLUDE_DIR} ${PEGTL_INCLUDE_DIR})
  target_link_libraries(raycast PRIVATE ZLIB::ZLIB)
  if(TARGET raycast_tests)
    target_link_libraries(raycast_tests PRIVATE ZLIB::ZLIB)  # tests/structure_test.cpp writes .gz files
  endif()
endfunction()
cmake_language(DEFER CALL raycast_implicit_link)
# The one file that includes gemmi is C++17, without UBSan's check of negative left shifts (it
# says why); the later -std wins.
set_source_files_properties(src/scene/load_structure.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17;-fno-sanitize=shift-base")
