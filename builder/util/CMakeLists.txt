# Bottom of the builder: small services every stage may use (progress reporting, params.csv,
# parameter header cells, input errors, atomic file writes and the interrupt handler, a parallel loop).
find_package(Threads REQUIRED)
add_library(isoquad_util STATIC progress.cpp params_csv.cpp parameter_header.cpp atomic_file.cpp interrupt.cpp
  parallel_for.cpp resource_usage.cpp)
target_include_directories(isoquad_util PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_util PUBLIC Threads::Threads)
