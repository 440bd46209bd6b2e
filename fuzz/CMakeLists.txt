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

# libFuzzer target over the STEP reader (builder/mesh/cad), when OpenCASCADE is installed:
# FUZZ_TARGET=step fuzz/run.sh SECONDS. Its sources are compiled here with instrumentation.
find_package(OpenCASCADE CONFIG QUIET)
if(OpenCASCADE_FOUND)
  set(FUZZ_OCCT TKSTEP TKIGES TKXSBase TKShHealing TKMesh TKFillet TKPrim TKBO TKTopAlgo TKGeomAlgo TKBRep
      TKGeomBase TKG3d TKG2d TKMath TKernel)
  file(GLOB FUZZ_CAD_SOURCES ${CMAKE_SOURCE_DIR}/builder/mesh/cad/*.cpp)
  add_executable(iq_fuzz_step fuzz_step.cpp ${FUZZ_CAD_SOURCES})
  target_include_directories(iq_fuzz_step PRIVATE ${CMAKE_SOURCE_DIR}/builder)
  target_include_directories(iq_fuzz_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(iq_fuzz_step PRIVATE ${FUZZ_OCCT})
  target_compile_options(iq_fuzz_step PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(iq_fuzz_step PRIVATE -fsanitize=fuzzer,address,undefined)
  add_executable(iq_fuzz_step_seeds step_seeds.cpp ${CMAKE_SOURCE_DIR}/tests/mesh/cad_fixtures.cpp)
  target_include_directories(iq_fuzz_step_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/mesh)
  target_include_directories(iq_fuzz_step_seeds SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_definitions(iq_fuzz_step_seeds PRIVATE ISOQUAD_TEST_OUT=".")
  target_link_libraries(iq_fuzz_step_seeds PRIVATE ${FUZZ_OCCT})
endif()
