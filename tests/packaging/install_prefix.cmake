# cmake -DBUILD=dir -DPREFIX=dir -DVERSION=x.y.z [-DCLI=ON] -P install_prefix.cmake
# Installs the build tree BUILD into a fresh PREFIX and checks what a user finds there: the
# runtime (shared with its SONAME links, static), isoquad.h, the CMake package with its version
# file, isoquad.pc, and (CLI=ON) a working bin/isoquad; (CLI=OFF) no bin/ at all.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD} failed (${rc}):\n${out}")
endif()
string(REGEX MATCH "^[0-9]+" major "${VERSION}")
foreach(f include/isoquad.h lib/libisoquad_runtime.a lib/libisoquad_runtime.so
          lib/libisoquad_runtime.so.${major} lib/libisoquad_runtime.so.${VERSION}
          lib/cmake/isoquad/isoquadConfig.cmake lib/cmake/isoquad/isoquadConfigVersion.cmake
          lib/cmake/isoquad/isoquadTargets.cmake lib/pkgconfig/isoquad.pc)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "${PREFIX}/${f} was not installed; installed:\n${out}")
  endif()
endforeach()
# The installed header must stand alone: it may include only the C library.
file(STRINGS "${PREFIX}/include/isoquad.h" includes REGEX "^#include")
foreach(line IN LISTS includes)
  if(NOT line MATCHES "^#include <(stddef|stdint)\\.h>$")
    message(FATAL_ERROR "the installed isoquad.h includes more than the C library: '${line}'")
  endif()
endforeach()
if(CLI)
  execute_process(COMMAND "${PREFIX}/bin/isoquad" --version RESULT_VARIABLE rc OUTPUT_VARIABLE v ERROR_VARIABLE v)
  if(NOT rc EQUAL 0 OR NOT v MATCHES "isoquad ${VERSION}")
    message(FATAL_ERROR "installed isoquad --version: exit ${rc}, '${v}' (expected 'isoquad ${VERSION}')")
  endif()
elseif(EXISTS "${PREFIX}/bin")
  file(GLOB bins "${PREFIX}/bin/*")
  message(FATAL_ERROR "a runtime-only install has programs: ${bins}")
endif()
message(STATUS "installed into ${PREFIX}")
