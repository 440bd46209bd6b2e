# The aligned seamless parameterization (builder/param/global) on small analytic meshes.
add_executable(test_global_param seamless_param_test.cpp)
target_link_libraries(test_global_param PRIVATE isoquad_global_param isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_global_param DISCOVERY_TIMEOUT 30)

# --param global against the per-patch maps through meshInstance (small generated shapes).
add_executable(test_global_layout global_layout_test.cpp)
target_link_libraries(test_global_layout PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_global_layout DISCOVERY_TIMEOUT 30)

# Layout embedding optimization (node relocation, arcs re-traced) on a hand-made layout.
add_executable(test_embedding_optimization embedding_optimization_test.cpp)
target_link_libraries(test_embedding_optimization PRIVATE isoquad_param GTest::gtest_main)
gtest_discover_tests(test_embedding_optimization DISCOVERY_TIMEOUT 30)

# Refinement of the parameterization's triangles round the cones (--param global-refined).
add_executable(test_refine_round refine_round_vertices_test.cpp)
target_link_libraries(test_refine_round PRIVATE isoquad_param GTest::gtest_main)
gtest_discover_tests(test_refine_round DISCOVERY_TIMEOUT 30)
