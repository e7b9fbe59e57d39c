find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(raycast_tests
  test_main.cpp
  lexer_test.cpp
  parser_test.cpp
  scene_chunks_test.cpp
  bands_test.cpp
  scene_build_test.cpp
  plane_test.cpp
  sphere_test.cpp
  cylinder_test.cpp
  triangle_test.cpp
  quadric_test.cpp
  primitives_test.cpp
  csg_test.cpp
  csg_packet_test.cpp
  object_transform_test.cpp
  texture_test.cpp
  mesh_texcoords_test.cpp
  image_test.cpp
  png_band_sizes_test.cpp
  exr_test.cpp
  command_modules_test.cpp
  bvh_test.cpp
  leaf_pack_test.cpp
  float_round_test.cpp
  scene_bvh_test.cpp
  transform_test.cpp
  wide_bvh_test.cpp
  record_columns_test.cpp
  frustum_test.cpp
  camera_test.cpp
  shading_test.cpp
  glass_test.cpp
  inside_shortcut_test.cpp
  few_objects_test.cpp
  listed_boxes_test.cpp
  last_depth_test.cpp
  blob_pictures_test.cpp
  listed_ties_test.cpp
  inside_clear_test.cpp
  area_light_test.cpp
  depth_of_field_test.cpp
  render_test.cpp
  packet_test.cpp
  plane_packet_test.cpp
  camera_rays_test.cpp
  srgb_lanes_test.cpp
  shade_packet_test.cpp
  pixel_key_test.cpp
  triangle_packet_leaf_test.cpp
  frustum_packet_bounds_test.cpp
  pack_early_stop_test.cpp
  mesh_spawn_test.cpp
  tile_projection_test.cpp
  tile_divisor_test.cpp
  unordered_occlusion_test.cpp
  seams_test.cpp
  cli_test.cpp
  stats_rays_line_test.cpp
  viewer_test.cpp
  view_cli_test.cpp
  animation_test.cpp
  animation_cli_test.cpp
  trajectory_test.cpp
  ${PROJECT_SOURCE_DIR}/src/app/frame_pattern.cpp
)
# Inlines the watertight pack test, which needs its products rounded one by one.
set_source_files_properties(pack_early_stop_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
foreach(test IN LISTS RAYCAST_MESH_TESTS RAYCAST_IMPLICIT_TESTS)
  target_sources(raycast_tests PRIVATE ${PROJECT_SOURCE_DIR}/${test})
endforeach()
# The mesh bench's shadow-ray origin (bench/mesh_spawn.h), which mesh_spawn_test.cpp checks; built
# from bench/ here, so the test builds with the benchmarks off too (RAYCAST_BUILD_BENCH).
target_sources(raycast_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/mesh_spawn.cpp)
target_include_directories(raycast_tests PRIVATE ${PROJECT_SOURCE_DIR})  # "bench/mesh_spawn.h"
# Reliability (docs/reliability.md): limits, interrupted renders, the bad-input catalogue, robustness.
target_sources(raycast_tests PRIVATE
  limits_test.cpp
  interrupt_test.cpp
  bad_inputs_test.cpp
  robustness_test.cpp
)
# mpirun -np 1..4 on one machine (docs/cluster.md), where raycast is built with MPI.
if(TARGET raycast_cluster)
  target_sources(raycast_tests PRIVATE cluster_test.cpp guided_grants_test.cpp mca_defaults_test.cpp)
  target_link_libraries(raycast_tests PRIVATE raycast_cluster)
  target_compile_definitions(raycast_tests PRIVATE RAYCAST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_link_libraries(raycast_tests PRIVATE raycast raycast_viewer GTest::gtest TBB::tbb OpenEXR::OpenEXR raycast_warnings raycast_isa)
# The GPU renderer's tests (on Mesa's llvmpipe where there is no GPU), when it is built.
if(RAYCAST_HAVE_GPU)
  foreach(test IN LISTS RAYCAST_GPU_TESTS)
    target_sources(raycast_tests PRIVATE ${PROJECT_SOURCE_DIR}/${test})
  endforeach()
  target_link_libraries(raycast_tests PRIVATE raycast_gpu)
endif()
target_compile_definitions(raycast_tests PRIVATE
  RAYCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAYCAST_CLI="$<TARGET_FILE:raycast_cli>")
add_dependencies(raycast_tests raycast_cli)
# RAYCAST_GL_DEBUG: the GPU renderer checks every GL call (src/gpu/gl_debug.h), in any build type.
gtest_discover_tests(raycast_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT RAYCAST_GL_DEBUG=1)

# The layers of src/ (docs/architecture.md): no folder includes one above it, and neither render
# nor accel names a shape kind. The second test runs the checker on a tree that crosses them.
add_test(NAME IncludeRules
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules/check.cmake)
add_test(NAME IncludeRulesCatchCrossings
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include_rules/crossed
          -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules/check.cmake)
set_tests_properties(IncludeRulesCatchCrossings PROPERTIES
  PASS_REGULAR_EXPRESSION "include rules: 4 violations")

# The installed library used from another CMake project (examples/render_from_cpp).
# With the Python module, it imports from the prefix it was installed to.
set(python_install)
if(TARGET raycast_python)
  string(JOIN "|" python_env ${RAYCAST_PYTHON_TEST_ENV})  # "|": a list would split the argument
  set(python_install -DPYTHON=${RAYCAST_PYTHON} -DPYTHON_DIR=${RAYCAST_PYTHON_INSTALL_DIR}
                     -DDEFAULT_PREFIX=${CMAKE_INSTALL_PREFIX} "-DPYTHON_ENV=${python_env}")
endif()
add_test(NAME InstallExample
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-example ${python_install}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example.cmake)

# The viewer in a real SDL window on a virtual display (tests/view_cli_test.cpp); those tests skip
# where there is no display, as in the plain run above. A 24-bit screen: xvfb-run's default is 8.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME ViewerUnderXvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:raycast_tests> --gtest_filter=*ViewCli*)
  set_tests_properties(ViewerUnderXvfb PROPERTIES TIMEOUT 300)
else()
  message(WARNING "xvfb-run not found: the viewer's window tests will not run (scripts/install-deps.sh installs it)")
endif()
