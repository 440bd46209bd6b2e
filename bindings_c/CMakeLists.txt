# isoquad.h: the public C API. Header only here; the runtime implements it.
add_library(isoquad_c_api INTERFACE)
target_include_directories(isoquad_c_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
