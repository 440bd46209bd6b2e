# Sampling designs of a parameter space: star, Smolyak sparse grid, maximin Latin hypercube.
# Pure C++ (no geometry): the CLI's `isoquad design` and the sample families use it.
add_library(isoquad_design STATIC
  parameter_spec.cpp star_design.cpp smolyak_grid.cpp latin_hypercube.cpp
  design_metrics.cpp design_csv.cpp)
target_include_directories(isoquad_design PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_design PUBLIC isoquad_util)
