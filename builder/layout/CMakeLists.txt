# isoquad_layout: the quad layout structure, its checks, arc counts, JSON and line exports.
add_library(isoquad_layout STATIC
  quad_layout.cpp
  layout_checks.cpp
  arc_geometry.cpp
  arc_counts.cpp
  layout_json.cpp
  layout_export.cpp)
target_include_directories(isoquad_layout PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_layout PUBLIC OpenMeshCore nlohmann_json::nlohmann_json isoquad_util
                      PRIVATE TinyGLTF::TinyGLTF)
