# Generates isoquad_rom_generated.h from the schema; both builder and runtime include it.
find_package(FlatBuffers CONFIG REQUIRED)

set(ISOQUAD_FBS ${CMAKE_CURRENT_SOURCE_DIR}/isoquad_rom.fbs)
set(ISOQUAD_FBS_OUT ${CMAKE_CURRENT_BINARY_DIR}/include/isoquad_rom_generated.h)
add_custom_command(
  OUTPUT ${ISOQUAD_FBS_OUT}
  COMMAND flatbuffers::flatc --cpp --cpp-std c++17 --scoped-enums
          -o ${CMAKE_CURRENT_BINARY_DIR}/include ${ISOQUAD_FBS}
  DEPENDS ${ISOQUAD_FBS} flatbuffers::flatc
  COMMENT "flatc: isoquad_rom.fbs"
  VERBATIM)
add_custom_target(isoquad_format_gen DEPENDS ${ISOQUAD_FBS_OUT})

# Header-only: the generated reader/builder plus FlatBuffers' own headers.
add_library(isoquad_format INTERFACE)
add_dependencies(isoquad_format isoquad_format_gen)
target_include_directories(isoquad_format INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)
get_target_property(_fb_inc flatbuffers::flatbuffers INTERFACE_INCLUDE_DIRECTORIES)
if(_fb_inc)
  target_include_directories(isoquad_format INTERFACE ${_fb_inc})
endif()
