# The fuzz build (docs/reliability.md, scripts/fuzz.sh): libFuzzer targets for the scene parser,
# the expression compiler and every file loader, with AddressSanitizer and UBSan, built with
# clang as a project of its own over the main one:
#
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz -j2
#   build-fuzz/fuzz_scene tests/fuzz/corpus/scene -max_total_time=60
cmake_minimum_required(VERSION 3.25)
project(raycast_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): CXX=clang++ cmake -S tests/fuzz -B build-fuzz")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Everything, the library included, is instrumented for coverage and checked by the sanitizers.
set(RAYCAST_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${RAYCAST_SANITIZE})
add_link_options(${RAYCAST_SANITIZE})

set(RAYCAST_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(RAYCAST_BUILD_BENCH OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. raycast EXCLUDE_FROM_ALL)

# One target per entry point; the loaders' targets exist once their loader does.
set(RAYCAST_FUZZ_TARGETS scene expr)
foreach(loader obj ply off)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../../src/scene/load_${loader}.cpp)
    list(APPEND RAYCAST_FUZZ_TARGETS ${loader})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../../src/scene/load_molecule.cpp)
  list(APPEND RAYCAST_FUZZ_TARGETS xyz pdb mmcif)
endif()

foreach(target IN LISTS RAYCAST_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE raycast raycast_warnings raycast_isa)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
string(REPLACE ";" " " targets "${RAYCAST_FUZZ_TARGETS}")
file(WRITE ${CMAKE_BINARY_DIR}/targets.txt "${targets}\n")
