# isoquad_family: family consistency (topology + feature graph), the first pass over a table.
add_library(isoquad_family STATIC family_check.cpp
  replay_layout.cpp build_instance.cpp build_family.cpp build_config.cpp build_report.cpp quads_folder.cpp
  slurm_plan.cpp carried_quads.cpp trial_mesh.cpp candidate_layouts.cpp)
target_include_directories(isoquad_family PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_family PUBLIC isoquad_mesh isoquad_util)
# The layout -> quads -> ROM pipeline (build_*, replay_*).
target_link_libraries(isoquad_family PUBLIC isoquad_decompose_general isoquad_transport isoquad_param isoquad_quads isoquad_rom)
