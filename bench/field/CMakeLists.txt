# Cross-field timing on an instance mesh (builder/field/README.md), and the cut of that field
# for the seamless parameterization (builder/param/global): `field_time MESH [QUADS.obj]`.
add_executable(field_time field_time.cpp)
target_link_libraries(field_time PRIVATE isoquad_field isoquad_global_param isoquad_family)
target_include_directories(field_time PRIVATE ${CMAKE_SOURCE_DIR}/bench/family)
if(TARGET isoquad_test_shapes)
  add_executable(bench_field bench_field.cpp)
  target_link_libraries(bench_field PRIVATE isoquad_field isoquad_test_shapes benchmark::benchmark)
else()
  message(STATUS "bench_field skipped: needs the test fixtures (ISOQUAD_BUILD_TESTS=ON)")
endif()
