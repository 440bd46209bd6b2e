# isoquad_param: a whole layout embedded on a mesh (cut into its patches) and the per-patch
# maps to the unit square (MVC, boundary by arc length) with their inverses (point location).
add_library(isoquad_param STATIC layout_embedding.cpp)
target_include_directories(isoquad_param PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_param PUBLIC isoquad_decompose isoquad_layout isoquad_surface)
add_subdirectory(global)
