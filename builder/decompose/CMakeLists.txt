# isoquad_decompose: feature regions (the surface split along its sharp curves), their
# classification, cuboid templates read from JSON, feature points, and the layout curves
# (nodes + arcs on the surface) of a whole mesh, replayable on every instance of a family.
add_library(isoquad_decompose STATIC
  loops.cpp
  region_kind.cpp
  schemes.cpp
  feature_regions.cpp
  templates.cpp
  cuboid/pant_ring.cpp
  cuboid/pant_four_cuboid.cpp
  cuboid/curvature_level.cpp
  cuboid/pant_corner_hub.cpp
  cuboid/pant_unit_maps.cpp
  cuboid/pant_feature_curves.cpp
  cuboid/pant_branch_arcs.cpp
  cuboid/loop_nodes.cpp
  cuboid/annulus_arcs.cpp
  cuboid/loops_sectors.cpp
  pants/pants_decomposition.cpp
  pants/pants_record.cpp
  pants/pants_criteria.cpp
  pants/pants_relax.cpp
  handles/homology.cpp
  handles/handle_loops.cpp
  handles/handle_loops_side.cpp
  handles/handle_sides.cpp
  handles/genus_cut.cpp
  direct/disk_layout.cpp
  direct/torus_layout.cpp
  decompose.cpp
  decompose_pants.cpp
  decompose_corners.cpp
  decompose_annuli.cpp
  region_layout.cpp
  cuboid/four_cuboid_pant.cpp
  cuboid/hub_ring_pant.cpp
  cuboid/corner_hub_pant.cpp
  cuboid/sectors_region.cpp
  cuboid/annulus_region.cpp
  cuboid/face_split.cpp
  pants/pants_region.cpp
  handles/genus_region.cpp
  direct/direct_regions.cpp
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
