# Timings of the surface machinery on ~5k- and ~20k-triangle meshes: run `bench_surface` by
# hand, numbers go in builder/surface/README.md. Reuses the surface tests' fixtures.
if(TARGET isoquad_test_shapes)
  add_executable(bench_surface bench_surface.cpp)
  target_include_directories(bench_surface PRIVATE ${CMAKE_SOURCE_DIR}/tests/surface)
  target_link_libraries(bench_surface PRIVATE isoquad_surface isoquad_test_shapes benchmark::benchmark)
else()
  message(STATUS "bench_surface skipped: needs the test fixtures (ISOQUAD_BUILD_TESTS=ON)")
endif()
