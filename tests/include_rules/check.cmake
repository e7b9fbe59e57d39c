# The layers of src/ (docs/architecture.md): each folder may include only the folders below it in
# the data flow, core <- geometry <- scene <- accel <- render <- app, with image beside geometry
# (it knows nothing of rays) and the viewer, the GPU renderer and the cluster scheduler beside
# render, above it (the viewer draws the GPU renderer's pictures, so it may include gpu). Render and accel name no particular shape kind: they reach the kinds through
# the registry (geometry/registry.h), accel through its traits (InnerAccel).
#
# cmake -DSOURCE_DIR=<a tree with src/> -P check.cmake: prints each violation as
# "file:line: what", then "include rules: N violations", and fails when N > 0.
set(allowed_core     core)
set(allowed_geometry core geometry)
set(allowed_image    core image)
set(allowed_scene    core geometry scene image)
set(allowed_accel    core geometry scene accel)
set(allowed_render   core geometry scene accel image render)
set(allowed_viewer   core geometry scene accel image render gpu viewer)
set(allowed_gpu      core geometry scene accel image render gpu)
set(allowed_cluster  core geometry scene accel image render cluster)
set(no_kind_names    render accel)

file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}/src ${SOURCE_DIR}/src/*.h ${SOURCE_DIR}/src/*.cpp)
set(count 0)
foreach(source IN LISTS sources)
  string(REGEX MATCH "^[^/]+" folder "${source}")
  if(NOT DEFINED allowed_${folder})  # app/ and the top-level raycast.h may include anything
    continue()
  endif()
  file(STRINGS ${SOURCE_DIR}/src/${source} lines)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([a-z_]+)/")
      list(FIND allowed_${folder} ${CMAKE_MATCH_1} found)
      if(found EQUAL -1)
        message("src/${source}:${line_number}: ${folder}/ may not include ${CMAKE_MATCH_1}/")
        math(EXPR count "${count} + 1")
      endif()
    endif()
    list(FIND no_kind_names ${folder} checked)
    if(NOT checked EQUAL -1 AND line MATCHES "ShapeKind::([A-Za-z]+)")
      message("src/${source}:${line_number}: ${folder}/ names the shape kind ShapeKind::${CMAKE_MATCH_1}")
      math(EXPR count "${count} + 1")
    endif()
  endforeach()
endforeach()
message("include rules: ${count} violations")
if(count GREATER 0)
  message(FATAL_ERROR "the layers of src/ are crossed (docs/architecture.md, \"What each folder may include\")")
endif()
