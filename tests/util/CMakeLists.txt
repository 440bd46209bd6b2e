# builder/util: atomic file writes, the interrupt handler (fork per signal test), header cells.
add_executable(test_util atomic_file_test.cpp parameter_header_test.cpp)
target_link_libraries(test_util PRIVATE isoquad_util GTest::gtest_main)
gtest_discover_tests(test_util DISCOVERY_TIMEOUT 30)
