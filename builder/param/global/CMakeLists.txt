# isoquad_global_param: the aligned seamless parameterization of issue 15 item 2 -- the cut
# through the cross field's cones, the constrained solve, the integer data read off a
# reference map. Downstream of field only.
add_library(isoquad_global_param STATIC cut_graph.cpp seamless_param.cpp chart_translations.cpp seamless_walk.cpp)
target_include_directories(isoquad_global_param PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_global_param PUBLIC isoquad_field Eigen3::Eigen)
