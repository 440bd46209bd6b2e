# Surface machinery on small meshes generated in code (tests/support shapes).
add_executable(test_surface
  surface_point_test.cpp harmonic_test.cpp iso_curves_test.cpp trace_test.cpp cut_test.cpp
  hole_fill_test.cpp square_map_test.cpp point_location_test.cpp curve_intersection_test.cpp
  pant_pipeline_test.cpp)
target_link_libraries(test_surface PRIVATE isoquad_surface isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_surface DISCOVERY_TIMEOUT 30)

