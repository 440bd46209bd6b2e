# isoquad_decompose_general: a conforming quad layout for any genus-0 feature regions (loop
# nodes, each region opened into a disk and cut into triangles, one midpoint subdivision).
add_library(isoquad_decompose_general STATIC
  layout_sink.cpp
  edge_path_arcs.cpp
  region_disk.cpp
  cell_triangulation.cpp
  region_cells.cpp
  cut_straightening.cpp
  general_layout.cpp)
target_link_libraries(isoquad_decompose_general PUBLIC isoquad_decompose)
