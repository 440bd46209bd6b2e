# isoquad_rom: snapshots -> POD -> kriging / RBF per mode -> errors -> the ROM file.
find_package(NLopt CONFIG REQUIRED)  # Debian's libnlopt(-cxx)-dev: target NLopt::nlopt
file(GLOB ISOQUAD_ROM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(isoquad_rom STATIC ${ISOQUAD_ROM_SOURCES})
target_include_directories(isoquad_rom PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_rom
  PUBLIC isoquad_quads isoquad_util isoquad_format Eigen3::Eigen
  PRIVATE NLopt::nlopt Threads::Threads
  # The ROM file's integrity trailer: the runtime's CRC-32C, one implementation for both sides.
  isoquad_runtime_static isoquad_c_api)
target_compile_definitions(isoquad_rom PRIVATE ISOQUAD_VERSION_STRING="${ISOQUAD_VERSION_STRING}")
