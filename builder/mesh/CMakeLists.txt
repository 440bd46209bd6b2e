# isoquad_mesh: reading, checks, repair, topology, sharp features, curvature.
# CGAL lives in two translation units only (self_intersections.cpp, curvature.cpp).
add_library(isoquad_mesh STATIC
  read_mesh.cpp read_stl.cpp read_off.cpp read_openmesh.cpp read_gltf.cpp
  soup_topology.cpp soup_repair.cpp soup_checks.cpp mesh_checks.cpp load_mesh.cpp
  topology.cpp components.cpp sharp_features.cpp feature_decision.cpp inspect_mesh.cpp
  self_intersections.cpp curvature.cpp angle_defects.cpp)
target_include_directories(isoquad_mesh PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_mesh
  PUBLIC isoquad_util OpenMeshCore Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF CGAL::CGAL CGAL::Eigen3_support)
