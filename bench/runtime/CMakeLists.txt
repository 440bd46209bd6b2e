# Runtime benchmark: eval of a 30,000-vertex, 15-mode, 65-point, 6-parameter model against
# the time to stream the same bytes (the memory-bandwidth floor). Results: docs/runtime-benchmark.md.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Threads REQUIRED)
add_executable(bench_runtime bench_eval.cpp synthetic_rom.cpp quantization_cost.cpp open_cost.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/rom_parts.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/rom_fit.cpp
  ${CMAKE_SOURCE_DIR}/tests/runtime/support/families.cpp)
target_include_directories(bench_runtime PRIVATE ${CMAKE_SOURCE_DIR}/tests/runtime)
target_link_libraries(bench_runtime PRIVATE isoquad_runtime_static isoquad_format Eigen3::Eigen benchmark::benchmark Threads::Threads)
