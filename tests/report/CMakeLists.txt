# builder/report: the rasteriser, charts and PNG files on known scenes; `isoquad report` on the
# coarse T-shape build of tests/family (its fixture) and on bad folders.
add_executable(test_report raster_test.cpp chart_test.cpp stb_image_impl.cpp)
target_link_libraries(test_report PRIVATE isoquad_report GTest::gtest_main)
gtest_discover_tests(test_report DISCOVERY_TIMEOUT 30)
