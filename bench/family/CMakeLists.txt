# Family meshing: time per instance (Google Benchmark) and landmark drift over a meshed family.
add_executable(bench_mesh_instance bench_mesh_instance.cpp)
target_link_libraries(bench_mesh_instance PRIVATE isoquad_family benchmark::benchmark)
target_include_directories(bench_mesh_instance PRIVATE ${CMAKE_SOURCE_DIR}/tests)
if(TARGET isoquad_test_shapes)
  target_link_libraries(bench_mesh_instance PRIVATE isoquad_test_shapes)
  target_compile_definitions(bench_mesh_instance PRIVATE ISOQUAD_HAVE_TEST_SHAPES=1)
endif()
add_executable(family_drift family_drift.cpp)
target_link_libraries(family_drift PRIVATE isoquad_family)
# Vertex analogy on an exact-analogy family (samples/affine): drift against A_i A_ref^-1 q_ref.
add_executable(affine_drift affine_drift.cpp)
target_link_libraries(affine_drift PRIVATE isoquad_family)
add_executable(quad_distance quad_distance.cpp)
target_link_libraries(quad_distance PRIVATE isoquad_family)
# Timed handle loops on real files (builder/decompose/README.md): reference + replays.
add_executable(handle_loops_measure handle_loops_measure.cpp)
target_link_libraries(handle_loops_measure PRIVATE isoquad_decompose)
# Grid-line kinks of every quad mesh of a --quads-out folder (builder/quads/grid_kink.h).
add_executable(grid_kinks grid_kinks.cpp)
target_link_libraries(grid_kinks PRIVATE isoquad_quads)
add_executable(kink_sites kink_sites.cpp)
target_link_libraries(kink_sites PRIVATE isoquad_quads isoquad_layout)
