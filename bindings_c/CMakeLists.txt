# isoquad.h: the public C API. Header only here; the runtime implements it.
add_library(isoquad_c_api INTERFACE)
target_include_directories(isoquad_c_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(isoquad_c_api PROPERTIES EXPORT_NAME headers)

# The header's IQ_VERSION_MAJOR/MINOR/PATCH must be the project's version: a host compares
# IQ_VERSION with iq_version() and the loader with the SONAME, so they may not drift apart.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/isoquad.h _iq_version_lines
     REGEX "^#define IQ_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
set(_iq_header_version "")
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "IQ_VERSION_${part} ([0-9]+)" _m "${_iq_version_lines}")
  if(NOT _m)
    message(FATAL_ERROR "bindings_c/isoquad.h: no '#define IQ_VERSION_${part} <number>' line")
  endif()
  list(APPEND _iq_header_version ${CMAKE_MATCH_1})
endforeach()
list(JOIN _iq_header_version "." _iq_header_version)
if(NOT _iq_header_version VERSION_EQUAL PROJECT_VERSION)
  message(FATAL_ERROR "bindings_c/isoquad.h says version ${_iq_header_version} (IQ_VERSION_MAJOR/MINOR/PATCH) "
                      "but CMakeLists.txt says project(isoquad VERSION ${PROJECT_VERSION}): make them equal")
endif()
if(PROJECT_VERSION_MINOR GREATER 99 OR PROJECT_VERSION_PATCH GREATER 9)
  message(FATAL_ERROR "IQ_VERSION = major*1000 + minor*10 + patch needs minor < 100 and patch < 10, "
                      "not ${PROJECT_VERSION}")
endif()
