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
)
target_link_libraries(raycast_tests PRIVATE raycast GTest::gtest raycast_warnings raycast_isa)
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(raycast_tests DISCOVERY_TIMEOUT 60)
