find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(raycast_tests
  test_main.cpp
  lexer_test.cpp
  parser_test.cpp
  scene_build_test.cpp
  plane_test.cpp
  sphere_test.cpp
  cylinder_test.cpp
  triangle_test.cpp
  quadric_test.cpp
  image_test.cpp
  bvh_test.cpp
  camera_test.cpp
  shading_test.cpp
  render_test.cpp
  cli_test.cpp
)
foreach(test IN LISTS RAYCAST_MESH_TESTS RAYCAST_IMPLICIT_TESTS)
  target_sources(raycast_tests PRIVATE ${PROJECT_SOURCE_DIR}/${test})
endforeach()
target_link_libraries(raycast_tests PRIVATE raycast GTest::gtest raycast_warnings raycast_isa)
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_CLI="$<TARGET_FILE:raycast_cli>")
add_dependencies(raycast_tests raycast_cli)
gtest_discover_tests(raycast_tests DISCOVERY_TIMEOUT 60)

# The installed library used from another CMake project (examples/render_from_cpp).
add_test(NAME InstallExample
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-example -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example.cmake)
