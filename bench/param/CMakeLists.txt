# Seamless parameterization time on ~20k-triangle generated meshes (builder/param/global).
if(TARGET isoquad_test_shapes)
  add_executable(bench_global_param bench_global_param.cpp)
  target_link_libraries(bench_global_param PRIVATE isoquad_global_param isoquad_test_shapes benchmark::benchmark)
else()
  message(STATUS "bench_global_param skipped: needs the test fixtures (ISOQUAD_BUILD_TESTS=ON)")
endif()
