# Quad extraction and quality benchmarks. They reuse the test fixtures (analytic layouts and
# triangle meshes), so they need ISOQUAD_BUILD_TESTS (the default).
if(TARGET isoquad_test_layouts AND TARGET isoquad_test_shapes)
  add_executable(bench_quads bench_quads.cpp)
  target_link_libraries(bench_quads PRIVATE isoquad_quads isoquad_test_layouts isoquad_test_shapes
                        benchmark::benchmark)
else()
  message(STATUS "bench_quads skipped: needs the test fixtures (ISOQUAD_BUILD_TESTS=ON)")
endif()
