# `cmake --install` puts the command, the library, its headers and a CMake package in place, so
# that another project can `find_package(raycast)` and link `raycast::raycast`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS raycast raycast_exr raycast_warnings raycast_isa EXPORT raycastTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS raycast_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS raycast_viewer_module raycast_exr_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/raycast)
foreach(module raycast_cluster_module raycast_gpu_module)
  if(TARGET ${module})
    install(TARGETS ${module} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/raycast)
  endif()
endforeach()
# Headers keep their folders (core/, scene/, ...) under include/raycast, next to raycast.h.
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/raycast
  FILES_MATCHING PATTERN "*.h" PATTERN "app" EXCLUDE PATTERN "viewer" EXCLUDE PATTERN "gpu" EXCLUDE)

install(EXPORT raycastTargets NAMESPACE raycast:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycast)
configure_package_config_file(cmake/raycastConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/raycastConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycast)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/raycastConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/raycastConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/raycastConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycast)
