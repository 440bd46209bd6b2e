# isoquad_field: cross fields on a triangle mesh (README.md): aligned to features and boundary,
# singular at prescribed vertices. Upstream of param (the aligned global parameterization).
add_library(isoquad_field STATIC connection.cpp feature_sectors.cpp trivial_connection.cpp field_indices.cpp
  cross_field.cpp)
target_include_directories(isoquad_field PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_field PUBLIC isoquad_mesh Eigen3::Eigen)
