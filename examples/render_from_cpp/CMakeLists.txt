# A separate project that uses an installed raycast: the way a user's program would.
cmake_minimum_required(VERSION 3.25)
project(render_from_cpp LANGUAGES CXX)

find_package(raycast REQUIRED)
add_executable(render_from_cpp main.cpp)
target_link_libraries(render_from_cpp PRIVATE raycast::raycast)
