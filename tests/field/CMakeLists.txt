# Cross fields on small analytic meshes (tests/support shapes and a pentagon built here).
add_executable(test_field cross_field_test.cpp)
target_link_libraries(test_field PRIVATE isoquad_field isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_field DISCOVERY_TIMEOUT 30)
