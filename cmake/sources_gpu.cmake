# The GPU renderer (src/gpu/, docs/gpu.md): OpenGL 4.5 compute shaders, GL entry points through
# libepoxy, contexts from EGL without a window. Optional: built when libepoxy with EGL support is
# found (scripts/install-deps.sh installs it with Mesa's llvmpipe, on which the GPU tests run);
# without it `--device gpu` says the build has no GPU renderer.
option(RAYCAST_GPU "Build the OpenGL compute renderer when libepoxy (with EGL) is found" ON)
set(RAYCAST_HAVE_GPU OFF)
if(RAYCAST_GPU)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
  endif()
  if(EPOXY_FOUND)
    pkg_get_variable(EPOXY_HAS_EGL epoxy epoxy_has_egl)
  endif()
  if(EPOXY_FOUND AND EPOXY_HAS_EGL STREQUAL "1")
    set(RAYCAST_HAVE_GPU ON)
  else()
    message(WARNING "libepoxy with EGL not found: the GPU renderer is not built (scripts/install-deps.sh installs it)")
  endif()
endif()

# The GLSL files, in src/gpu/shaders/, embedded into the library by cmake/embed_shaders.cmake.
set(RAYCAST_GPU_SHADERS
  common.glsl sampler.glsl shapes.glsl wide_bvh.glsl mesh.glsl interval.glsl blob_field.glsl
  root_isolation.glsl blob.glsl implicit_field.glsl implicit.glsl objects.glsl scene_bvh.glsl
  shading.glsl trace.glsl resolve.glsl display_picture.glsl display_overlay.glsl
)
set(RAYCAST_GPU_TESTS tests/gpu_test.cpp tests/gpu_surface_test.cpp tests/gpu_layout_test.cpp tests/gpu_kernels_test.cpp
                      tests/gpu_shading_test.cpp)

if(RAYCAST_HAVE_GPU)
  set(shader_paths "")
  foreach(name IN LISTS RAYCAST_GPU_SHADERS)
    list(APPEND shader_paths ${PROJECT_SOURCE_DIR}/src/gpu/shaders/${name})
  endforeach()
  set(embedded ${PROJECT_BINARY_DIR}/generated/gpu/shader_files.cpp)
  string(REPLACE ";" "," shader_names "${RAYCAST_GPU_SHADERS}")
  add_custom_command(OUTPUT ${embedded}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/src/gpu/shaders
            -DFILES=${shader_names} -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
    DEPENDS ${shader_paths} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
    COMMENT "Embedding the GPU renderer's shaders" VERBATIM)
  add_library(raycast_gpu STATIC
    src/gpu/gl_context.cpp
    src/gpu/gl_debug.cpp
    src/gpu/gl_objects.cpp
    src/gpu/shader_sources.cpp
    src/gpu/scene_buffers.cpp
    src/gpu/glsl_expression.cpp
    src/gpu/trace_program.cpp
    src/gpu/gpu_scene.cpp
    src/gpu/gpu_renderer.cpp
    ${embedded}
  )
  target_link_libraries(raycast_gpu PUBLIC raycast PkgConfig::EPOXY PRIVATE raycast_warnings raycast_isa)
  target_compile_definitions(raycast_gpu PUBLIC RAYCAST_HAVE_GPU=1)
endif()
