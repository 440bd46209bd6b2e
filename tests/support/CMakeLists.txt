# Fixtures for every test area: meshes of known topology generated in code, and file writers.
# Imported targets are directory-scoped: find them here too (builder/ finds its own).
find_package(OpenMesh REQUIRED CONFIG)
find_package(TinyGLTF CONFIG REQUIRED)
add_library(isoquad_test_shapes STATIC shapes.cpp shapes_holes.cpp shapes_genus.cpp write_mesh.cpp reference_charts.cpp)
target_include_directories(isoquad_test_shapes PUBLIC ${CMAKE_SOURCE_DIR}/builder
                                                      ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(isoquad_test_shapes PUBLIC OpenMeshCore PRIVATE TinyGLTF::TinyGLTF)

add_executable(test_shapes test_shapes.cpp)
target_link_libraries(test_shapes PRIVATE isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_shapes DISCOVERY_TIMEOUT 30)
