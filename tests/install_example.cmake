# Installs raycast into a fresh prefix, builds examples/render_from_cpp against it with
# find_package(raycast), and runs it on the notes' example: the library as a user consumes it.
# Run as: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_example.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
endfunction()
step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/render_from_cpp" -B "${WORK_DIR}/build"
     -G Ninja "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
step("${WORK_DIR}/build/render_from_cpp" "${SOURCE_DIR}/scenes/notes-example.scene" "${WORK_DIR}/out.png")
if(NOT EXISTS "${WORK_DIR}/out.png")
  message(FATAL_ERROR "the example wrote no picture")
endif()
# The installed command finds its viewer module: a missing scene is reported by the viewer
# itself, not as a module that failed to load.
execute_process(COMMAND "${prefix}/bin/raycast" view "${WORK_DIR}/no-such.scene"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 1 OR NOT out MATCHES "cannot open scene file")
  message(FATAL_ERROR "the installed raycast view did not run its module (${rc}):\n${out}")
endif()
# ... and its EXR module, for an .exr picture.
step("${prefix}/bin/raycast" render "${SOURCE_DIR}/scenes/notes-example.scene" -W 16 -H 16 --quiet -o "${WORK_DIR}/out.exr")
if(NOT EXISTS "${WORK_DIR}/out.exr")
  message(FATAL_ERROR "the installed raycast wrote no .exr picture")
endif()
# The Python module imports from where it was installed; and for the default prefix that is a
# folder the interpreter searches by itself, so the README's `cmake --install build` is all a
# user needs before `python3 -c "import raycast"`.
if(PYTHON)
  string(REPLACE "|" ";" python_env "${PYTHON_ENV}")  # the sanitizers' runtime, in the asan preset
  step(${CMAKE_COMMAND} -E env ${python_env} "PYTHONPATH=${prefix}/${PYTHON_DIR}" ${PYTHON} -c
       "import raycast; assert raycast.__file__.startswith('${prefix}/'), raycast.__file__")
  step(${PYTHON} -c "import sys; d = '${DEFAULT_PREFIX}/${PYTHON_DIR}'; assert d in sys.path, (d, sys.path)")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
