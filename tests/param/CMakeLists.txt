# The aligned seamless parameterization (builder/param/global) on small analytic meshes.
add_executable(test_global_param seamless_param_test.cpp)
target_link_libraries(test_global_param PRIVATE isoquad_global_param isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_global_param DISCOVERY_TIMEOUT 30)
