find_package(benchmark REQUIRED)

add_executable(raycast_bench scene_bench.cpp)
target_link_libraries(raycast_bench PRIVATE raycast benchmark::benchmark raycast_warnings raycast_isa)
target_compile_definitions(raycast_bench PRIVATE RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
