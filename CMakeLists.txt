cmake_minimum_required(VERSION 3.25)
project(raycast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAYCAST_BUILD_TESTS "Build the test suite" ON)
option(RAYCAST_BUILD_BENCH "Build the benchmarks" ON)

find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenEXR 3 REQUIRED)  # .exr output (image/write_exr.cpp) and input (image/read_exr.cpp): raycast_exr
find_path(STB_IMAGE_DIR stb/stb_image.h REQUIRED)  # TGA and PPM input (image/read_stb.cpp); Debian's libstb-dev

# Flags as INTERFACE targets (pbrt's habit): warnings for our own code, and the instruction set.
# The BVH traversals, the triangle test and the blob's sums are written in AVX2 intrinsics
# (<immintrin.h>) with no portable fallback, so raycast builds for x86-64 only, with the
# instruction set fixed at x86-64-v3 (AVX2, FMA): a binary built here runs on any such machine
# and on no older one.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  message(FATAL_ERROR "raycast needs an x86-64 target with AVX2 and FMA (x86-64-v3): its BVH traversals "
                      "and intersection kernels are AVX2 intrinsics without a portable fallback, so "
                      "'${CMAKE_SYSTEM_PROCESSOR}' is not supported")
endif()
add_library(raycast_warnings INTERFACE)
target_compile_options(raycast_warnings INTERFACE -Wall -Wextra)
add_library(raycast_isa INTERFACE)
target_compile_options(raycast_isa INTERFACE -march=x86-64-v3)

include(cmake/sources_mesh.cmake)
include(cmake/sources_implicit.cmake)

add_library(raycast
  ${RAYCAST_MESH_SOURCES}
  ${RAYCAST_IMPLICIT_SOURCES}
  src/core/error.cpp
  src/core/srgb_curve.cpp
  src/core/suggest.cpp
  src/core/transform.cpp
  src/scene/lexer.cpp
  src/scene/parser.cpp
  src/scene/block_reader.cpp
  src/scene/build.cpp
  src/scene/scene_chunks.cpp
  src/scene/animation.cpp
  src/scene/block_checks.cpp
  src/scene/blocks/plane.cpp
  src/scene/blocks/sphere.cpp
  src/scene/blocks/cylinder.cpp
  src/scene/blocks/triangle.cpp
  src/scene/blocks/quadric.cpp
  src/scene/blocks/box.cpp
  src/scene/blocks/torus.cpp
  src/scene/blocks/cone.cpp
  src/scene/blocks/disc.cpp
  src/scene/blocks/csg.cpp
  src/scene/shape_block.cpp
  src/scene/texture.cpp
  src/scene/load_texture.cpp
  src/scene/load_scene.cpp
  src/scene/read_file.cpp
  src/scene/memory_budget.cpp
  src/geometry/plane.cpp
  src/geometry/sphere.cpp
  src/geometry/cylinder.cpp
  src/geometry/triangle.cpp
  src/geometry/quadric.cpp
  src/geometry/box.cpp
  src/geometry/torus.cpp
  src/geometry/cone.cpp
  src/geometry/disc.cpp
  src/accel/bvh_build.cpp
  src/accel/wide_bvh.cpp
  src/accel/wide_build.cpp
  src/accel/wide_entry.cpp
  src/accel/scene_bvh.cpp
  src/accel/scene_accel.cpp
  src/accel/scene_accel_packet.cpp
  src/accel/tile_projection.cpp
  src/accel/box_neighbours.cpp
  src/accel/inside_clear.cpp
  src/accel/csg_accel.cpp
  src/render/camera.cpp
  src/render/sampler.cpp
  src/render/shading.cpp
  src/render/aov.cpp
  src/render/view.cpp
  src/render/film.cpp
  src/render/backend.cpp
  src/render/tbb_tile_scheduler.cpp
  src/render/cpu_renderer.cpp
  src/render/bands.cpp
  src/render/renderer.cpp
  src/render/render_aov_layers.cpp
  src/render/progress.cpp
  src/render/frame_scene.cpp
  src/image/srgb.cpp
  src/image/rows8.cpp
  src/image/write_image.cpp
  src/image/write_png.cpp
  src/image/write_tga.cpp
  src/image/write_ppm.cpp
  src/image/write_pfm.cpp
  src/image/write_jpeg.cpp
  src/image/read_image.cpp
  src/image/read_stb.cpp
)
add_library(raycast::raycast ALIAS raycast)
target_include_directories(raycast PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include/raycast>
  $<INSTALL_INTERFACE:include>)
target_include_directories(raycast PRIVATE ${STB_IMAGE_DIR})
target_link_libraries(raycast
  PUBLIC fmt::fmt
  PRIVATE TBB::tbb PNG::PNG JPEG::JPEG raycast_warnings raycast_isa)
target_compile_features(raycast PUBLIC cxx_std_20)

# The EXR writer and reader, with OpenEXR, which every program linking raycast links too, except
# one that sets the property RAYCAST_EXR_ON_DEMAND and brings its own (the command: it loads
# them from the module raycast-exr.so only for an .exr picture, app/exr_on_demand.cpp, since
# loading OpenEXR's libraries costs every process about 3.5 ms: docs/speed.md, "Loading shared
# libraries").
add_library(raycast_exr STATIC src/image/write_exr.cpp src/image/read_exr.cpp)
target_link_libraries(raycast_exr PUBLIC raycast PRIVATE OpenEXR::OpenEXR raycast_warnings raycast_isa)
target_link_libraries(raycast INTERFACE
  $<BUILD_INTERFACE:$<$<NOT:$<BOOL:$<TARGET_PROPERTY:RAYCAST_EXR_ON_DEMAND>>>:raycast_exr>>
  $<INSTALL_INTERFACE:raycast::raycast_exr>)  # an installed library's users always link the codec
add_library(raycast_exr_module MODULE src/image/exr_module_entry.cpp)
set_target_properties(raycast_exr_module PROPERTIES
  OUTPUT_NAME raycast-exr PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(raycast_exr_module PRIVATE raycast_exr raycast_warnings raycast_isa)
target_link_options(raycast_exr_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

include(cmake/sources_gpu.cmake)

# The interactive viewer (`raycast view`, docs/viewer.md): SDL2 lives here alone, so the core
# library, the command and programs linking the library stay free of any window system. Only
# window.cpp includes SDL; the rest is plain logic the unit tests link.
find_package(SDL2 REQUIRED)
add_library(raycast_viewer STATIC
  src/viewer/orbit_camera.cpp
  src/viewer/controls.cpp
  src/viewer/progressive.cpp
  src/viewer/timeline.cpp
  src/viewer/file_watch.cpp
  src/viewer/event_replay.cpp
  src/viewer/live_scene.cpp
  src/viewer/bitmap_font.cpp
  src/viewer/overlay.cpp
  src/viewer/window.cpp
  src/viewer/viewer.cpp
)
target_link_libraries(raycast_viewer PUBLIC raycast PRIVATE SDL2::SDL2 raycast_warnings raycast_isa)
# The viewer on the GPU (viewer/gpu_view.h) where the GPU renderer is built.
if(RAYCAST_HAVE_GPU)
  target_sources(raycast_viewer PRIVATE src/viewer/gl_display.cpp src/viewer/gpu_view.cpp)
  target_link_libraries(raycast_viewer PRIVATE raycast_gpu)
else()
  target_sources(raycast_viewer PRIVATE src/viewer/gpu_view_none.cpp)
endif()

# ... and the command loads it as a module only for `raycast view` (src/viewer/module_entry.cpp
# says why). --exclude-libs keeps the module's copy of the library to itself.
add_library(raycast_viewer_module MODULE src/viewer/module_entry.cpp)
set_target_properties(raycast_viewer_module PROPERTIES
  OUTPUT_NAME raycast-viewer PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(raycast_viewer_module PRIVATE raycast_viewer raycast_warnings raycast_isa)
target_link_options(raycast_viewer_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

# Rendering across the ranks of an MPI job (docs/cluster.md): built when CMake finds MPI (Debian's
# libopenmpi-dev); without it raycast renders in one process, as it always did. Only the C API
# is used, so the deprecated C++ bindings stay out.
option(RAYCAST_WITH_MPI "Build the MPI tile and frame schedulers when MPI is found" ON)
if(RAYCAST_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
if(RAYCAST_WITH_MPI AND MPI_CXX_FOUND)
  add_library(raycast_cluster STATIC
    src/cluster/launched.cpp
    src/cluster/mca_defaults.cpp
    src/cluster/mpi_session.cpp
    src/cluster/item_dealer.cpp
    src/cluster/mpi_tile_scheduler.cpp
  )
  target_link_libraries(raycast_cluster PUBLIC raycast MPI::MPI_CXX PRIVATE raycast_warnings raycast_isa)
  target_compile_definitions(raycast_cluster PUBLIC RAYCAST_WITH_MPI)
  # Where Open MPI reads its system parameter file (cluster/mca_defaults.cpp looks at it too).
  set(RAYCAST_MPI_SYSCONFDIR /etc/openmpi)
  find_program(RAYCAST_OMPI_INFO ompi_info)
  if(RAYCAST_OMPI_INFO)
    execute_process(COMMAND ${RAYCAST_OMPI_INFO} --path sysconfdir OUTPUT_VARIABLE sysconf OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    if(sysconf MATCHES "Sysconfdir: *(.+)$")
      set(RAYCAST_MPI_SYSCONFDIR ${CMAKE_MATCH_1})
    endif()
  endif()
  set_source_files_properties(src/cluster/mca_defaults.cpp PROPERTIES
    COMPILE_DEFINITIONS "RAYCAST_MPI_SYSCONFDIR=\"${RAYCAST_MPI_SYSCONFDIR}\"")
  # ... which the command loads as a module only under an MPI launcher (cluster/cluster_job.h):
  # loading Open MPI's libraries costs every process about 4.7 ms (docs/speed.md).
  add_library(raycast_cluster_module MODULE src/cluster/module_entry.cpp)
  set_target_properties(raycast_cluster_module PROPERTIES
    OUTPUT_NAME raycast-cluster PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} RAYCAST_EXR_ON_DEMAND ON)
  target_link_libraries(raycast_cluster_module PRIVATE raycast_cluster raycast_warnings raycast_isa)
  target_link_options(raycast_cluster_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  message(STATUS "MPI found: mpirun -np N raycast render ... deals tiles and frames over the ranks")
else()
  message(STATUS "MPI not found (or RAYCAST_WITH_MPI=OFF): raycast renders in one process")
endif()

add_executable(raycast_cli
  src/app/main.cpp
  src/app/job.cpp
  src/app/interrupt.cpp
  src/app/frame_pattern.cpp
  src/app/frame_work.cpp
  src/app/poster.cpp
  src/app/render_command.cpp
  src/app/threads_option.cpp
  src/app/view_command.cpp
  src/app/viewer_module.cpp
  src/app/module_loader.cpp
  src/app/exr_on_demand.cpp
)
set_target_properties(raycast_cli PROPERTIES OUTPUT_NAME raycast RAYCAST_EXR_ON_DEMAND ON)
target_link_libraries(raycast_cli PRIVATE raycast CLI11::CLI11 ${CMAKE_DL_LIBS} raycast_warnings raycast_isa)
if(RAYCAST_HAVE_GPU)
  # The GPU renderer is a module the command loads for `--device gpu` or `auto` only
  # (app/gpu_module.h): loading libepoxy costs every process about 2.7 ms (docs/speed.md).
  target_sources(raycast_cli PRIVATE src/app/gpu_render.cpp)
  add_library(raycast_gpu_module MODULE src/app/gpu_module_entry.cpp)
  set_target_properties(raycast_gpu_module PROPERTIES
    OUTPUT_NAME raycast-gpu PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} RAYCAST_EXR_ON_DEMAND ON)
  target_link_libraries(raycast_gpu_module PRIVATE raycast_gpu raycast_warnings raycast_isa)
  target_link_options(raycast_gpu_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  add_dependencies(raycast_cli raycast_gpu_module)
else()
  target_sources(raycast_cli PRIVATE src/app/gpu_render_none.cpp)
endif()
if(TARGET raycast_cluster_module)
  target_sources(raycast_cli PRIVATE src/cluster/launched.cpp)
  target_compile_definitions(raycast_cli PRIVATE RAYCAST_WITH_MPI)
  add_dependencies(raycast_cli raycast_cluster_module)
endif()
add_dependencies(raycast_cli raycast_viewer_module raycast_exr_module)
include(GNUInstallDirs)
file(RELATIVE_PATH module_dir_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/raycast)
target_compile_definitions(raycast_cli PRIVATE RAYCAST_MODULE_DIR_FROM_BIN="${module_dir_from_bin}")

if(RAYCAST_BUILD_TESTS)
  enable_testing()
endif()
include(cmake/python.cmake)
if(RAYCAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RAYCAST_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
