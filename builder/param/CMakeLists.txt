# isoquad_param: a whole layout embedded on a mesh (cut into its patches) and the per-patch
# maps to the unit square (MVC, boundary by arc length) with their inverses (point location).
# global_layout_maps: the same patch maps read off one seamless parameterization (--param global).
add_library(isoquad_param STATIC layout_embedding.cpp global_layout_maps.cpp global_solve.cpp embedding_optimization.cpp split_feature_corners.cpp refine_round_vertices.cpp)
target_include_directories(isoquad_param PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_param PUBLIC isoquad_decompose isoquad_layout isoquad_surface isoquad_global_param)
add_subdirectory(global)
