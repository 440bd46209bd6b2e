# Quad extraction and quality measures, on the analytic layouts of tests/layout.
add_executable(test_quads test_extract_quads.cpp test_quality.cpp test_quality_report.cpp
  test_grid_kink.cpp)
target_link_libraries(test_quads PRIVATE isoquad_quads isoquad_test_layouts isoquad_test_shapes
                      GTest::gtest_main)
gtest_discover_tests(test_quads DISCOVERY_TIMEOUT 30)
