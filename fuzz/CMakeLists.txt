# libFuzzer target over the ROM loader (top-level option ISOQUAD_FUZZ; needs clang):
#   cmake -S . -B build-fuzz -G Ninja -DISOQUAD_FUZZ=ON -DCMAKE_C_COMPILER=clang \
#         -DCMAKE_CXX_COMPILER=clang++ -DISOQUAD_BUILD_BUILDER=OFF -DISOQUAD_BUILD_TESTS=OFF \
#         -DISOQUAD_BUILD_BENCH=OFF
# fuzz/run.sh does this and runs it. The runtime sources are compiled again here with
# coverage instrumentation so the fuzzer sees inside the loader.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ISOQUAD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
find_package(Eigen3 3.3 REQUIRED CONFIG)

file(GLOB FUZZ_RUNTIME_SOURCES ${CMAKE_SOURCE_DIR}/runtime/*.cpp ${CMAKE_SOURCE_DIR}/runtime/*.c)
add_executable(iq_fuzz_load fuzz_load.cpp ${FUZZ_RUNTIME_SOURCES})
target_link_libraries(iq_fuzz_load PRIVATE isoquad_c_api isoquad_format m)
target_compile_options(iq_fuzz_load PRIVATE -g -O1 -fno-exceptions -fno-rtti
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(iq_fuzz_load PRIVATE -fsanitize=fuzzer,address,undefined)

# Seed corpus generator: the same analytic ROMs the runtime tests use.
add_executable(iq_fuzz_seeds ${CMAKE_SOURCE_DIR}/tests/runtime/make_test_roms.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/rom_parts.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/rom_fit.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/families.cpp
  ${CMAKE_SOURCE_DIR}/runtime/checksum.cpp ${CMAKE_SOURCE_DIR}/runtime/error.cpp)
target_include_directories(iq_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/runtime)
target_link_libraries(iq_fuzz_seeds PRIVATE isoquad_format isoquad_c_api Eigen3::Eigen)
