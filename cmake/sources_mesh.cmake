# Sources of triangle meshes (OBJ, PLY, OFF; watertight triangles; mesh BVH), relative to the
# project root: RAYCAST_MESH_SOURCES go into the library, RAYCAST_MESH_TESTS into raycast_tests.
set(RAYCAST_MESH_SOURCES)
set(RAYCAST_MESH_TESTS)
set(RAYCAST_MESH_BENCH)  # bench/*.cpp files, each its own Google Benchmark executable
