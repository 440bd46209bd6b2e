# builder/mesh on fixtures generated in code (tests/support).
add_executable(test_mesh
  topology_test.cpp features_test.cpp feature_decision_test.cpp components_test.cpp curvature_test.cpp read_test.cpp checks_test.cpp fuzz_test.cpp)
target_link_libraries(test_mesh PRIVATE isoquad_mesh isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_mesh DISCOVERY_TIMEOUT 30)

# CAD input: STEP/BREP fixtures written in the test with OpenCASCADE (modelling + STEP writer).
find_package(OpenCASCADE CONFIG REQUIRED)
add_executable(test_cad cad_test.cpp cad_fixtures.cpp)
set_source_files_properties(cad_fixtures.cpp PROPERTIES INCLUDE_DIRECTORIES ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(test_cad PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}" ISOQUAD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(test_cad PRIVATE isoquad_mesh TKSTEP TKIGES TKXSBase TKFillet TKPrim TKBO TKTopAlgo TKBRep TKMath TKernel
  GTest::gtest_main)
gtest_discover_tests(test_cad DISCOVERY_TIMEOUT 30)

# CAD families through layout + meshing (layout on one filleted box, instances meshed with it).
add_executable(test_cad_family cad_family_test.cpp cad_fixtures.cpp)
target_compile_definitions(test_cad_family PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
target_link_libraries(test_cad_family PRIVATE isoquad_family TKSTEP TKIGES TKXSBase TKFillet TKPrim TKBO TKTopAlgo TKBRep
  TKMath TKernel GTest::gtest_main)
gtest_discover_tests(test_cad_family DISCOVERY_TIMEOUT 30)
