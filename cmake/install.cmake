# `cmake --install BUILD --prefix P` installs heave as a CMake package:
#   P/include/heave/...                       the public headers (core; api's with HEAVE_BUILD_SERVICE)
#   P/lib/libheave_core.a (and libheave_api.a)
#   P/lib/cmake/heave/heaveConfig.cmake, heaveConfigVersion.cmake, heaveTargets.cmake
# so that another project writes
#   find_package(heave 0.1 CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE heave::core)      # or heave::api for the JSON documents
# The test scripts/test_package.sh builds tests/package/ against exactly this.
include(CMakePackageConfigHelpers)

set(HEAVE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/heave)
set(HEAVE_EXPORTED_TARGETS heave_core)
set(HEAVE_PACKAGE_HAS_API OFF)
if(HEAVE_BUILD_SERVICE)
  list(APPEND HEAVE_EXPORTED_TARGETS heave_api)
  set(HEAVE_PACKAGE_HAS_API ON)
endif()

install(TARGETS ${HEAVE_EXPORTED_TARGETS} EXPORT heaveTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/heave DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(HEAVE_BUILD_SERVICE)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/api/include/heave DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()

install(EXPORT heaveTargets NAMESPACE heave:: DESTINATION ${HEAVE_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/heaveConfig.cmake.in
  ${PROJECT_BINARY_DIR}/heaveConfig.cmake INSTALL_DESTINATION ${HEAVE_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/heaveConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/heaveConfig.cmake ${PROJECT_BINARY_DIR}/heaveConfigVersion.cmake
  DESTINATION ${HEAVE_INSTALL_CMAKEDIR})
