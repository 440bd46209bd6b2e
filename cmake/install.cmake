# What `cmake --install BUILD --prefix P` puts in P (docs/packaging.md):
#   lib/libisoquad_runtime.so{,.1,.1.1.0}, lib/libisoquad_runtime.a, include/isoquad.h,
#   bin/isoquad (with the builder), lib/cmake/isoquad/ (find_package(isoquad CONFIG):
#   isoquad::runtime, isoquad::runtime_static), lib/pkgconfig/isoquad.pc.
# The installed header needs nothing else: FlatBuffers is compiled into the runtime.
include(CMakePackageConfigHelpers)

set(ISOQUAD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/isoquad)

install(TARGETS isoquad_runtime isoquad_runtime_static isoquad_c_api
  EXPORT isoquadTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_SOURCE_DIR}/bindings_c/isoquad.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET isoquad)
  install(TARGETS isoquad RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The web viewer's files, where an installed `isoquad view` looks first
  # (<bindir>/../share/isoquad/viewer). The `viewer` target is outside `all` (emscripten is
  # slow and optional), so the stage is installed only when it was built; otherwise the install
  # says so and `isoquad view` from the prefix explains how to get the files.
  if(ISOQUAD_HAVE_VIEWER)
    install(DIRECTORY ${ISOQUAD_VIEWER_STAGE}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/isoquad/viewer OPTIONAL)
    install(CODE "if(NOT EXISTS \"${ISOQUAD_VIEWER_STAGE}/index.html\")
  message(STATUS \"isoquad: web viewer not installed: build the `viewer` target first\")
endif()")
  endif()
endif()

install(EXPORT isoquadTargets NAMESPACE isoquad:: DESTINATION ${ISOQUAD_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/isoquadConfig.cmake.in
  ${CMAKE_BINARY_DIR}/packaging/isoquadConfig.cmake INSTALL_DESTINATION ${ISOQUAD_CMAKE_DIR})
# The API changes compatibly within a major version (new functions, fields at the end).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/packaging/isoquadConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/packaging/isoquadConfig.cmake
              ${CMAKE_BINARY_DIR}/packaging/isoquadConfigVersion.cmake
        DESTINATION ${ISOQUAD_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place (${pcfiledir}), so the file is
# right whatever --prefix the install is given.
file(RELATIVE_PATH ISOQUAD_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" ISOQUAD_PC_TO_PREFIX "${ISOQUAD_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/isoquad.pc.in ${CMAKE_BINARY_DIR}/packaging/isoquad.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/packaging/isoquad.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
