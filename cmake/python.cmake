# The Python module `raycast` (python/raycast_module.cpp, docs/python.md), built when pybind11 and
# a python3 with NumPy (the module returns NumPy arrays) are found: the first python3 on PATH
# that imports numpy, so an interpreter without it (a pyenv or conda one ahead of Debian's) is
# passed over. RAYCAST_PYTHON_INSTALL_DIR is where `cmake --install` puts it, relative to the
# prefix: that interpreter's own site folder for it (Debian's python3 reads
# /usr/local/lib/python3.11/dist-packages, so the default prefix needs no PYTHONPATH).
function(raycast_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(RAYCAST_PYTHON NAMES python3 VALIDATOR raycast_python_has_numpy)
if(NOT RAYCAST_PYTHON)
  message(STATUS "raycast Python module not built: no python3 with NumPy (python3-numpy)")
  return()
endif()
set(Python3_EXECUTABLE ${RAYCAST_PYTHON})
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the interpreter found above
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "raycast Python module not built: it needs python3-dev and pybind11-dev for ${RAYCAST_PYTHON}")
  return()
endif()

pybind11_add_module(raycast_python NO_EXTRAS python/raycast_module.cpp)  # no LTO: the library is built without it
set_target_properties(raycast_python PROPERTIES OUTPUT_NAME raycast LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(raycast_python PRIVATE raycast raycast_warnings raycast_isa)
target_compile_definitions(raycast_python PRIVATE RAYCAST_VERSION="${PROJECT_VERSION}")

execute_process(COMMAND ${RAYCAST_PYTHON} -c
  "import pathlib, sysconfig; print(pathlib.PurePath(*pathlib.PurePath(sysconfig.get_path('platlib')).parts[-3:]).as_posix())"
  OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RAYCAST_PYTHON_INSTALL_DIR ${site} CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS raycast_python LIBRARY DESTINATION ${RAYCAST_PYTHON_INSTALL_DIR})

# Under the sanitizers the interpreter, which is not instrumented, needs their runtime loaded first,
# with libstdc++ (ASan's interceptor of __cxa_throw finds the real one only if it is loaded by
# then), and its own allocations at exit are not leaks of ours: the environment every test that
# imports the module runs it in.
set(RAYCAST_PYTHON_TEST_ENV)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6 OUTPUT_VARIABLE cxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(RAYCAST_PYTHON_TEST_ENV "LD_PRELOAD=${asan}:${cxx}" "ASAN_OPTIONS=detect_leaks=0")
endif()

if(RAYCAST_BUILD_TESTS)
  # The pytest suite (tests/python), on the module as built.
  add_test(NAME PythonModule COMMAND ${RAYCAST_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set(environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "RAYCAST_CLI=$<TARGET_FILE:raycast_cli>"
                  "RAYCAST_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1" ${RAYCAST_PYTHON_TEST_ENV})
  set_tests_properties(PythonModule PROPERTIES ENVIRONMENT "${environment}" TIMEOUT 300)
endif()
