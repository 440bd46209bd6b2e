# ROM build time at the paper's sizes (docs/rom-benchmark.md records the numbers).
add_executable(bench_rom rom_bench.cpp)
target_link_libraries(bench_rom PRIVATE isoquad_rom benchmark::benchmark)
add_executable(bench_rom_sharing sharing_accuracy.cpp)
target_link_libraries(bench_rom_sharing PRIVATE isoquad_rom)
