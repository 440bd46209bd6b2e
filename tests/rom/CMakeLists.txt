# ROM builder tests: analytic quad families generated in code (rom_test_families.h).
add_executable(rom_tests
  quad_mesh_io_test.cpp rom_inputs_test.cpp pod_test.cpp interpolation_test.cpp rom_test.cpp)
target_link_libraries(rom_tests PRIVATE isoquad_rom GTest::gtest_main)
target_compile_definitions(rom_tests PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(rom_tests DISCOVERY_TIMEOUT 30)

# The runtime evaluating the builder's files (the two sides of the schema).
if(TARGET isoquad_runtime_static)
  add_executable(rom_runtime_tests runtime_match_test.cpp)
  target_link_libraries(rom_runtime_tests PRIVATE isoquad_rom isoquad_runtime_static GTest::gtest_main)
  target_compile_definitions(rom_runtime_tests PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
  gtest_discover_tests(rom_runtime_tests DISCOVERY_TIMEOUT 30)
endif()
