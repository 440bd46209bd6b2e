# isoquad_mesh: reading, checks, repair, topology, sharp features, curvature.
# CGAL lives in two translation units only (self_intersections.cpp, curvature.cpp);
# OpenCASCADE only in cad/ (isoquad_cad, whose header is plain C++).
add_subdirectory(cad)
add_library(isoquad_mesh STATIC
  read_mesh.cpp read_stl.cpp read_off.cpp read_openmesh.cpp read_gltf.cpp read_cad_soup.cpp
  soup_topology.cpp soup_repair.cpp soup_checks.cpp mesh_checks.cpp load_mesh.cpp
  topology.cpp components.cpp sharp_features.cpp feature_curves.cpp feature_decision.cpp brep_tags.cpp brep_features.cpp
  inspect_mesh.cpp
  self_intersections.cpp curvature.cpp angle_defects.cpp)
target_include_directories(isoquad_mesh PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_mesh
  PUBLIC isoquad_util isoquad_cad OpenMeshCore Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF CGAL::CGAL CGAL::Eigen3_support)
