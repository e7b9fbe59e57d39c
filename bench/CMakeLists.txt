find_package(benchmark REQUIRED)

# One executable per benchmark file, named after it (scene_bench.cpp -> raycast_scene_bench).
foreach(bench IN ITEMS bench/scene_bench.cpp bench/parse_bench.cpp LISTS RAYCAST_MESH_BENCH RAYCAST_IMPLICIT_BENCH)
  get_filename_component(name ${bench} NAME_WE)
  add_executable(raycast_${name} ${PROJECT_SOURCE_DIR}/${bench})
  target_link_libraries(raycast_${name} PRIVATE raycast benchmark::benchmark raycast_warnings raycast_isa)
  target_compile_definitions(raycast_${name} PRIVATE RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(raycast_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # shipped_scene.h
endforeach()
# The mesh bench's shadow-ray origin (mesh_spawn.h), which tests/CMakeLists.txt builds into the tests too.
target_sources(raycast_mesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench/mesh_spawn.cpp)

# Not a benchmark: counts surface defects in pictures the raycast command wrote (see its header).
add_executable(raycast_surface_defects ${PROJECT_SOURCE_DIR}/bench/surface_defects.cpp)
target_link_libraries(raycast_surface_defects PRIVATE raycast raycast_warnings raycast_isa)
target_include_directories(raycast_surface_defects PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The GPU benchmark (docs/gpu.md), where the GPU renderer is built; scripts/gpu-check.sh runs it.
if(RAYCAST_HAVE_GPU)
  add_executable(raycast_gpu_bench ${PROJECT_SOURCE_DIR}/bench/gpu_bench.cpp)
  target_link_libraries(raycast_gpu_bench PRIVATE raycast_gpu TBB::tbb raycast_warnings raycast_isa)
  target_compile_definitions(raycast_gpu_bench PRIVATE RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Embree 3's sphere geometry on a scene's spheres (bench/sphere_embree_bench.cpp), where Embree
# is found (cmake/sources_mesh.cmake looks for it).
if(embree_FOUND)
  add_executable(raycast_sphere_embree_bench ${PROJECT_SOURCE_DIR}/bench/sphere_embree_bench.cpp)
  target_link_libraries(raycast_sphere_embree_bench PRIVATE raycast embree TBB::tbb raycast_warnings raycast_isa)
endif()
