# Sources of triangle meshes (OBJ, PLY, OFF; watertight triangles; mesh BVH), relative to the
# project root: RAYCAST_MESH_SOURCES go into the library, RAYCAST_MESH_TESTS into raycast_tests.
set(RAYCAST_MESH_SOURCES
  src/geometry/mesh.cpp
  src/scene/blocks/mesh.cpp
  src/accel/mesh_accel.cpp
  src/accel/triangle_bvh_build.cpp
  src/accel/triangle_bvh_traverse.cpp
  src/accel/triangle_bvh_packet.cpp
  src/scene/mesh_file.cpp
  src/scene/load_mesh.cpp
  src/scene/load_obj.cpp
  src/scene/load_ply.cpp
  src/scene/load_off.cpp
)
set(RAYCAST_MESH_TESTS
  tests/mesh_test.cpp
  tests/mesh_loader_test.cpp
)
set(RAYCAST_MESH_BENCH bench/mesh_bench.cpp)  # one executable per file (this one has its own main)

# The watertight triangle test needs every product rounded on its own (no fused multiply-add):
# see src/geometry/watertight_triangle.h. Only the traversals (single rays, packets) include it.
set_source_files_properties(src/accel/triangle_bvh_traverse.cpp src/accel/triangle_bvh_packet.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# Embree 3, optional: bench/mesh_bench.cpp prints its figures next to raycast's when found.
find_package(embree 3 QUIET)

# Runs at the end of the top-level CMakeLists.txt, once the targets below exist.
function(raycast_mesh_link)
  if(TARGET raycast_mesh_bench AND embree_FOUND)
    target_link_libraries(raycast_mesh_bench PRIVATE embree)
    target_compile_definitions(raycast_mesh_bench PRIVATE RAYCAST_HAVE_EMBREE)
  endif()
endfunction()
cmake_language(DEFER CALL raycast_mesh_link)
