# builder/family: params.csv parsing and the family consistency check on generated meshes.
add_executable(test_family params_csv_test.cpp family_check_test.cpp)
target_link_libraries(test_family PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_family DISCOVERY_TIMEOUT 30)
include(${CMAKE_CURRENT_SOURCE_DIR}/build_tshape.cmake)  # isoquad build/mesh on the coarse T-shape (decompose developer)
