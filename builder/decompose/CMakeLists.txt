# isoquad_decompose: feature regions (the surface split along its sharp curves), their
# classification, cuboid templates read from JSON, feature points, and the layout curves
# (nodes + arcs on the surface) of a whole mesh, replayable on every instance of a family.
add_library(isoquad_decompose STATIC
  loops.cpp
  feature_regions.cpp
  templates.cpp
  pant_ring.cpp
  pant_four_cuboid.cpp
  curvature_level.cpp
  pant_corner_hub.cpp
  pant_unit_maps.cpp
  pant_feature_curves.cpp
  pant_branch_arcs.cpp
  loop_nodes.cpp
  annulus_arcs.cpp
  loops_sectors.cpp
  pants_decomposition.cpp
  pants_record.cpp
  pants_criteria.cpp
  pants_relax.cpp
  homology.cpp
  handle_loops.cpp
  handle_loops_side.cpp
  handle_sides.cpp
  genus_cut.cpp
  disk_layout.cpp
  torus_layout.cpp
  decompose.cpp
  decompose_pants.cpp
  decompose_corners.cpp
  decompose_annuli.cpp
  decomposition_record.cpp)
target_include_directories(isoquad_decompose PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_decompose PUBLIC isoquad_mesh isoquad_surface nlohmann_json::nlohmann_json)
# The built-in templates are data: embed templates/default.json as a string at build time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/templates/default.json ISOQUAD_DEFAULT_TEMPLATES)
configure_file(templates/default_json.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/decompose_default_templates.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS templates/default.json)
target_include_directories(isoquad_decompose PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The general construction (issue 16, item 1): its own library, downstream of the templates'.
add_subdirectory(general)
