# builder/mesh on fixtures generated in code (tests/support).
add_executable(test_mesh
  topology_test.cpp features_test.cpp feature_decision_test.cpp components_test.cpp curvature_test.cpp read_test.cpp checks_test.cpp fuzz_test.cpp)
target_link_libraries(test_mesh PRIVATE isoquad_mesh isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_mesh DISCOVERY_TIMEOUT 30)
