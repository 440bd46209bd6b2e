# builder/decompose (+ param, family build_*): templates, feature regions, smooth-pant and
# replay tests on generated shapes; CLI tests on them.
add_executable(test_decompose templates_test.cpp regions_test.cpp pant_layout_test.cpp loop_nodes_test.cpp annulus_arcs_test.cpp cylinder_layout_test.cpp pants_decomposition_test.cpp pants_relax_test.cpp direct_layouts_test.cpp casting_layout_test.cpp corner_layout_test.cpp region_layout_test.cpp)
target_link_libraries(test_decompose PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
target_compile_definitions(test_decompose PRIVATE
  ISOQUAD_TEMPLATES_FILE="${CMAKE_SOURCE_DIR}/builder/decompose/templates/default.json"
  ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(test_decompose DISCOVERY_TIMEOUT 30)
# The general construction (decompose/general): analytic meshes, laid out and transported.
add_executable(test_general_layout general_layout_test.cpp)
target_link_libraries(test_general_layout PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_general_layout DISCOVERY_TIMEOUT 30)

# CLI: layout on a smooth pant, replay on a stretched one (same connectivity), refusal of a cylinder.
set(out ${ISOQUAD_TEST_OUT}/decompose)

# A coarse sample family laid out on one instance (FIXTURE sample_<SAMPLE> from tests/samples),
# the layout replayed by `isoquad mesh` on each of INSTANCES (pure quads), and the two SAME
# instances' quads compared face by face: tests decompose.cli.<prefix>_layout (its output
# must match REGEX), _mesh_<i>, _same_faces.
function(layout_replay_tests prefix)
  cmake_parse_arguments(A "" "SAMPLE;STEM;REFERENCE;CONFIG;REGEX" "INSTANCES;SAME" ${ARGN})
  set(dir ${ISOQUAD_TEST_OUT}/samples/${A_SAMPLE})
  set(config)
  if(A_CONFIG)
    set(config --config ${CMAKE_CURRENT_SOURCE_DIR}/${A_CONFIG})
  endif()
  add_test(NAME decompose.cli.${prefix}_layout
    COMMAND $<TARGET_FILE:isoquad> layout ${dir}/${A_STEM}_${A_REFERENCE}.stl ${config} -o ${out}/${prefix}_layout.json)
  set_tests_properties(decompose.cli.${prefix}_layout PROPERTIES FIXTURES_REQUIRED sample_${A_SAMPLE}
    FIXTURES_SETUP decompose_${prefix}_layout LABELS nosan PASS_REGULAR_EXPRESSION "${A_REGEX}")
  foreach(i ${A_INSTANCES})
    add_test(NAME decompose.cli.${prefix}_mesh_${i}
      COMMAND $<TARGET_FILE:isoquad> mesh ${dir}/${A_STEM}_${i}.stl --layout ${out}/${prefix}_layout.json
              -o ${out}/${prefix}_${i}.obj --no-distance --quiet)
    set_tests_properties(decompose.cli.${prefix}_mesh_${i} PROPERTIES
      FIXTURES_REQUIRED "sample_${A_SAMPLE};decompose_${prefix}_layout" FIXTURES_SETUP decompose_${prefix}_${i}
      LABELS nosan PASS_REGULAR_EXPRESSION " 1.000 ")
  endforeach()
  list(GET A_SAME 0 a)
  list(GET A_SAME 1 b)
  add_test(NAME decompose.cli.${prefix}_same_faces
    COMMAND ${CMAKE_COMMAND} -DA=${out}/${prefix}_${a}.obj -DB=${out}/${prefix}_${b}.obj
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_faces.cmake)
  set_tests_properties(decompose.cli.${prefix}_same_faces PROPERTIES LABELS nosan
    FIXTURES_REQUIRED "decompose_${prefix}_${a};decompose_${prefix}_${b}")
endfunction()
file(MAKE_DIRECTORY ${out})
add_executable(decompose_write_shapes write_shapes.cpp)
target_link_libraries(decompose_write_shapes PRIVATE isoquad_test_shapes)
add_test(NAME decompose.cli.write_shapes COMMAND decompose_write_shapes ${out})
set_tests_properties(decompose.cli.write_shapes PROPERTIES FIXTURES_SETUP decompose_shapes)
add_test(NAME decompose.cli.layout_pants
  COMMAND $<TARGET_FILE:isoquad> layout ${out}/pants.stl -o ${out}/pants_layout.json --edge-length 0.05 --lines-out ${out}/pants_layout.obj --quiet)
set_tests_properties(decompose.cli.layout_pants PROPERTIES FIXTURES_REQUIRED decompose_shapes
  FIXTURES_SETUP decompose_pants_layout PASS_REGULAR_EXPRESSION "region 0: pant .* 15 patches")  # the default template: four-cuboid
foreach(m pants pants_stretched)
  add_test(NAME decompose.cli.mesh_${m}
    COMMAND $<TARGET_FILE:isoquad> mesh ${out}/${m}.stl --layout ${out}/pants_layout.json -o ${out}/${m}_quads.obj --quiet)
  set_tests_properties(decompose.cli.mesh_${m} PROPERTIES FIXTURES_REQUIRED "decompose_shapes;decompose_pants_layout"
    FIXTURES_SETUP decompose_${m}_quads PASS_REGULAR_EXPRESSION " 1.000 ")
endforeach()
add_test(NAME decompose.cli.same_connectivity
  COMMAND ${CMAKE_COMMAND} -DA=${out}/pants_quads.obj -DB=${out}/pants_stretched_quads.obj
          -P ${CMAKE_CURRENT_SOURCE_DIR}/same_faces.cmake)
set_tests_properties(decompose.cli.same_connectivity PROPERTIES
  FIXTURES_REQUIRED "decompose_pants_quads;decompose_pants_stretched_quads")
add_test(NAME decompose.cli.replay_refuses_cylinder
  COMMAND $<TARGET_FILE:isoquad> mesh ${out}/cylinder.stl --layout ${out}/pants_layout.json -o ${out}/cyl.obj --quiet)
set_tests_properties(decompose.cli.replay_refuses_cylinder PROPERTIES
  FIXTURES_REQUIRED "decompose_shapes;decompose_pants_layout"
  PASS_REGULAR_EXPRESSION "cylinder.stl: layout replay failed: feature graph differs from the reference: 2 boundary loops, reference has 3")
# --param global: one seamless parameterization instead of the patch maps; the same faces.
add_test(NAME decompose.cli.mesh_pants_global
  COMMAND $<TARGET_FILE:isoquad> mesh ${out}/pants.stl --layout ${out}/pants_layout.json -o ${out}/pants_global_quads.obj
          --param global --no-distance)
set_tests_properties(decompose.cli.mesh_pants_global PROPERTIES FIXTURES_REQUIRED "decompose_shapes;decompose_pants_layout"
  FIXTURES_SETUP decompose_pants_global_quads PASS_REGULAR_EXPRESSION "global parameterization: [0-9]+ cones, 0 folded triangles")
add_test(NAME decompose.cli.global_same_connectivity
  COMMAND ${CMAKE_COMMAND} -DA=${out}/pants_quads.obj -DB=${out}/pants_global_quads.obj
          -P ${CMAKE_CURRENT_SOURCE_DIR}/same_faces.cmake)
set_tests_properties(decompose.cli.global_same_connectivity PROPERTIES
  FIXTURES_REQUIRED "decompose_pants_quads;decompose_pants_global_quads")
add_test(NAME decompose.cli.mesh_refuses_unknown_param
  COMMAND $<TARGET_FILE:isoquad> mesh ${out}/pants.stl --layout ${out}/pants_layout.json -o x.obj --param mips)
set_tests_properties(decompose.cli.mesh_refuses_unknown_param PROPERTIES PASS_REGULAR_EXPRESSION "--param must be patch-maps, global, global-refined, global-opt or carried")
add_test(NAME decompose.cli.mesh_needs_layout COMMAND $<TARGET_FILE:isoquad> mesh ${out}/pants.stl -o x.obj)
set_tests_properties(decompose.cli.mesh_needs_layout PROPERTIES PASS_REGULAR_EXPRESSION "missing --layout")

target_sources(test_decompose PRIVATE four_cuboid_test.cpp curvature_level_test.cpp pants_criteria_test.cpp)
# The four-cuboid pant scheme: unit tests on smooth pants; CLI on coarse T-shape instances (fixture sample_t_shape from
# tests/samples): 15 patches (3 under the central cuboid, 4 per branch), the 4 junction-curve
# corners irregular; replayed on another instance: pure quads, same faces.
set(tshape ${ISOQUAD_TEST_OUT}/samples/t_shape)
layout_replay_tests(four_cuboid_tshape SAMPLE t_shape STEM tshape REFERENCE 000 CONFIG four_cuboid_config.json
  INSTANCES 000 017 SAME 000 017 REGEX "layout: 20 nodes \\(4 irregular\\), [0-9]+ arcs, 15 patches")
# Feature points (config "feature_points", the paper's set C): 4 points on the coarse T-shape's
# junction, 35 degrees off the main tube's axis, set the hub square's corners on the reference;
# the recorded fractions replay on another instance (pure quads, same faces as the reference);
# 3 points are refused by name.
layout_replay_tests(feature_points_tshape SAMPLE t_shape STEM tshape REFERENCE 000 CONFIG feature_points_config.json
  INSTANCES 000 017 SAME 000 017 REGEX "layout: 20 nodes \\(4 irregular\\), [0-9]+ arcs, 15 patches")
add_test(NAME decompose.cli.feature_points_three_refused
  COMMAND $<TARGET_FILE:isoquad> layout ${tshape}/tshape_000.stl --config ${CMAKE_CURRENT_SOURCE_DIR}/feature_points_three_config.json
          -o ${out}/tshape_feature_points_three.json)
set_tests_properties(decompose.cli.feature_points_three_refused PROPERTIES FIXTURES_REQUIRED sample_t_shape LABELS nosan
  PASS_REGULAR_EXPRESSION "tshape_000.stl: region 0: pant .*: four-cuboid: 3 feature points for the hub square's corners, it takes 4")

# inspect --pants-out: the smooth pant is one pant; a cylinder has no pants (named error).
add_test(NAME decompose.cli.inspect_pants_out
  COMMAND $<TARGET_FILE:isoquad> inspect ${out}/pants.stl --no-curvature --pants-out ${out}/pants_pants.ply)
set_tests_properties(decompose.cli.inspect_pants_out PROPERTIES FIXTURES_REQUIRED decompose_shapes
  PASS_REGULAR_EXPRESSION "whole surface: 1 pants .* 1 pants written to")
add_test(NAME decompose.cli.inspect_pants_refuses_cylinder
  COMMAND $<TARGET_FILE:isoquad> inspect ${out}/cylinder.stl --no-curvature --pants-out ${out}/cyl_pants.ply)
set_tests_properties(decompose.cli.inspect_pants_refuses_cylinder PROPERTIES FIXTURES_REQUIRED decompose_shapes
  PASS_REGULAR_EXPRESSION "cylinder.stl: --pants-out: neither a genus-0 surface with >= 3 boundaries nor any feature region")
add_test(NAME decompose.cli.inspect_pants_replay
  COMMAND $<TARGET_FILE:isoquad> inspect ${out}/pants_stretched.stl --no-curvature --pants-reference ${out}/pants.stl
          --pants-out ${out}/pants_stretched_pants.ply)
set_tests_properties(decompose.cli.inspect_pants_replay PROPERTIES FIXTURES_REQUIRED decompose_shapes
  PASS_REGULAR_EXPRESSION "whole surface: 1 pants \\(each genus 0, 3 boundaries\\), replayed")
add_test(NAME decompose.cli.inspect_pants_bad_criterion
  COMMAND $<TARGET_FILE:isoquad> inspect ${out}/pants.stl --no-curvature --pants-criterion area --pants-out ${out}/x.ply)
set_tests_properties(decompose.cli.inspect_pants_bad_criterion PROPERTIES FIXTURES_REQUIRED decompose_shapes
  PASS_REGULAR_EXPRESSION "pants.stl: --pants-out: unknown --pants-criterion 'area'")
# Homology generators and handle loops: a separate executable, so it needs only isoquad_decompose.
# handle_loops_test.cpp checks loops with CGAL's homotopy test (one CGAL TU).
find_package(CGAL 5.5 REQUIRED)
add_executable(test_handle_loops homology_test.cpp handle_loops_test.cpp)
target_link_libraries(test_handle_loops PRIVATE isoquad_decompose isoquad_test_shapes CGAL::CGAL GTest::gtest_main)
gtest_discover_tests(test_handle_loops DISCOVERY_TIMEOUT 30)

# CLI: direct layouts (no pants step): disk O-grid and one-patch torus, each replayed on a
# deformed copy with the same connectivity.
foreach(shape disk torus)
  if(shape STREQUAL "disk")
    set(other disk_bent)
    set(expect "region 0: disk .*5 patches")
  else()
    set(other torus_scaled)
    set(expect "region 0: genus-1-loops-0 .*1 patches")
  endif()
  add_test(NAME decompose.cli.layout_${shape}
    COMMAND $<TARGET_FILE:isoquad> layout ${out}/${shape}.stl -o ${out}/${shape}_layout.json --edge-length 0.1 --quiet)
  set_tests_properties(decompose.cli.layout_${shape} PROPERTIES FIXTURES_REQUIRED decompose_shapes
    FIXTURES_SETUP decompose_${shape}_layout PASS_REGULAR_EXPRESSION "${expect}")
  foreach(m ${shape} ${other})
    add_test(NAME decompose.cli.mesh_${m}
      COMMAND $<TARGET_FILE:isoquad> mesh ${out}/${m}.stl --layout ${out}/${shape}_layout.json -o ${out}/${m}_quads.obj --quiet)
    set_tests_properties(decompose.cli.mesh_${m} PROPERTIES FIXTURES_REQUIRED "decompose_shapes;decompose_${shape}_layout"
      FIXTURES_SETUP decompose_${m}_quads PASS_REGULAR_EXPRESSION " 1.000 ")
  endforeach()
  add_test(NAME decompose.cli.same_connectivity_${shape}
    COMMAND ${CMAKE_COMMAND} -DA=${out}/${shape}_quads.obj -DB=${out}/${other}_quads.obj
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_faces.cmake)
  set_tests_properties(decompose.cli.same_connectivity_${shape} PROPERTIES
    FIXTURES_REQUIRED "decompose_${shape}_quads;decompose_${other}_quads")
endforeach()

# Genus-g layouts (handle loops, then pants): 8 layouts of 2.5-3.4k-triangle genus-2/3 shapes
# take 6-76 s each under Debug ASan+UBSan (clean, 2026-12-13): nosan, in their own executable.
add_executable(test_genus_layout genus_layout_test.cpp)
target_link_libraries(test_genus_layout PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
target_compile_definitions(test_genus_layout PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(test_genus_layout DISCOVERY_TIMEOUT 30 PROPERTIES LABELS nosan)
# CLI: a smooth closed genus-2 surface (handle loops, then pants) laid out (test
# decompose.cli.layout_genus2<SUFFIX>, with CONFIG if given; output must match REGEX), meshed
# and replayed on a stretched copy with the same connectivity (nosan: 20-40 s each under ASan).
function(genus2_replay_tests suffix)
  cmake_parse_arguments(A "" "CONFIG;REGEX" "" ${ARGN})
  set(config)
  if(A_CONFIG)
    set(config --config ${CMAKE_CURRENT_SOURCE_DIR}/${A_CONFIG})
  endif()
  add_test(NAME decompose.cli.layout_genus2${suffix}
    COMMAND $<TARGET_FILE:isoquad> layout ${out}/genus2.stl ${config} -o ${out}/genus2${suffix}_layout.json --edge-length 0.12)
  set_tests_properties(decompose.cli.layout_genus2${suffix} PROPERTIES FIXTURES_REQUIRED decompose_shapes
    FIXTURES_SETUP decompose_genus2${suffix}_layout LABELS nosan PASS_REGULAR_EXPRESSION "${A_REGEX}")
  foreach(m genus2 genus2_stretched)
    add_test(NAME decompose.cli.mesh_${m}${suffix}
      COMMAND $<TARGET_FILE:isoquad> mesh ${out}/${m}.stl --layout ${out}/genus2${suffix}_layout.json -o ${out}/${m}${suffix}_quads.obj --quiet)
    set_tests_properties(decompose.cli.mesh_${m}${suffix} PROPERTIES FIXTURES_REQUIRED "decompose_shapes;decompose_genus2${suffix}_layout"
      FIXTURES_SETUP decompose_${m}${suffix}_quads LABELS nosan PASS_REGULAR_EXPRESSION " 1.000 ")
  endforeach()
  add_test(NAME decompose.cli.same_connectivity_genus2${suffix}
    COMMAND ${CMAKE_COMMAND} -DA=${out}/genus2${suffix}_quads.obj -DB=${out}/genus2_stretched${suffix}_quads.obj
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_faces.cmake)
  set_tests_properties(decompose.cli.same_connectivity_genus2${suffix} PROPERTIES LABELS nosan
    FIXTURES_REQUIRED "decompose_genus2${suffix}_quads;decompose_genus2_stretched${suffix}_quads")
endfunction()
genus2_replay_tests("" REGEX "region 0: genus-2-loops-0 .*16 nodes")
# The config's pants criterion ("pants_criterion", pants_criteria.h): the smooth genus 2 by
# symmetry, replayed on its stretched copy (still mirror-symmetric) with the same faces; an
# unknown criterion is refused by name.
genus2_replay_tests(_symmetry CONFIG pants_symmetry_config.json REGEX "16 nodes \\(8 irregular\\)")
add_test(NAME decompose.cli.pants_criterion_refused
  COMMAND $<TARGET_FILE:isoquad> layout ${out}/genus2.stl --config ${CMAKE_CURRENT_SOURCE_DIR}/pants_criterion_bad_config.json
          -o ${out}/genus2_bad_criterion.json)
set_tests_properties(decompose.cli.pants_criterion_refused PROPERTIES FIXTURES_REQUIRED decompose_shapes LABELS nosan
  PASS_REGULAR_EXPRESSION "pants_criterion_bad_config.json: \"pants_criterion\" must be \"length\", \"balance\", \"curvature\" or \"symmetry\"")

# The smooth hub's junction square from curvature (templates "hub_square": "auto", the
# default): on the coarse filleted T-shape (no sharp curve) the square lies in the fillet band
# on the reference, replays on other instances (pure quads, same faces); with the fixed level
# ("hub_square": "level") it sits up the branch arm and the same check fails.
set(tfillet ${ISOQUAD_TEST_OUT}/samples/t_shape_fillet)
layout_replay_tests(fillet_tshape SAMPLE t_shape_fillet STEM tshapefillet REFERENCE 000
  INSTANCES 000 007 030 SAME 000 030 REGEX "layout: 20 nodes \\(4 irregular\\), [0-9]+ arcs, 15 patches")
find_program(ISOQUAD_CHECK_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME decompose.cli.fillet_square_in_band
  COMMAND ${ISOQUAD_CHECK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_square_on_fillet.py ${out}/fillet_tshape_layout.json
          ${tfillet}/landmarks.json tshapefillet_000.stl)
set_tests_properties(decompose.cli.fillet_square_in_band PROPERTIES LABELS nosan
  FIXTURES_REQUIRED "sample_t_shape_fillet;decompose_fillet_tshape_layout" PASS_REGULAR_EXPRESSION "hub square in the fillet band")
add_test(NAME decompose.cli.fillet_level_layout
  COMMAND $<TARGET_FILE:isoquad> layout ${tfillet}/tshapefillet_000.stl --config ${CMAKE_CURRENT_SOURCE_DIR}/hub_square_level_config.json
          -o ${out}/fillet_level_layout.json --quiet)
set_tests_properties(decompose.cli.fillet_level_layout PROPERTIES LABELS nosan
  FIXTURES_REQUIRED sample_t_shape_fillet FIXTURES_SETUP decompose_fillet_level_layout)
add_test(NAME decompose.cli.fillet_level_square_off_band
  COMMAND ${ISOQUAD_CHECK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_square_on_fillet.py ${out}/fillet_level_layout.json
          ${tfillet}/landmarks.json tshapefillet_000.stl)
set_tests_properties(decompose.cli.fillet_level_square_off_band PROPERTIES LABELS nosan
  FIXTURES_REQUIRED "sample_t_shape_fillet;decompose_fillet_level_layout" PASS_REGULAR_EXPRESSION "FAIL: the hub square is not in the fillet band")

target_sources(test_decompose PRIVATE pant_unit_maps_test.cpp)
# The four-cuboid by the paper's unit-square maps ("construction": "paper-maps") on the coarse
# T-shape: same layout counts, pure quads, same faces on another instance.
layout_replay_tests(paper_maps_tshape SAMPLE t_shape STEM tshape REFERENCE 000 CONFIG paper_maps_config.json
  INSTANCES 000 017 SAME 000 017 REGEX "layout: 20 nodes \\(4 irregular\\), [0-9]+ arcs, 15 patches")

# Corner loops (the plate: box faces, two holes): the coarse sample plate laid out on
# plate_000 (top and bottom corner-grid pants: 13 rectangles and an O-grid block round each
# hole; the side faces split where the grid's lines meet the rim, 2 hole walls), replayed on
# plate_017: pure quads, same faces; on plate_031 (r1 = 4, sep = 30), plate_035 (r1 = r2 = 4),
# plate_037 (r1 = 9, r2 = 4), where the four-cuboid's lower corners once folded quads, and
# plate_006 (sep = 40), where a grid node snapped after its lines were drawn lost a patch corner.
layout_replay_tests(plate SAMPLE plate STEM plate REFERENCE 000 INSTANCES 000 006 017 031 035 037 SAME 000 017
  REGEX "pant .*corner loop 7: 4 corners.*layout: 64 nodes \\(24 irregular\\), 132 arcs, 66 patches")

# The casting (genus 5, flange faces with 4 bolt holes: loops-6 regions, "sectors" template):
# the coarse sample laid out on casting_000 (4 radials per flange face, an O-grid round each
# hole, the annulus waves up the hub and down the bore and bolt walls), replayed on casting_010
# and casting_032 (both failed as references under the pants route) and casting_049 (folded
# a quad with gradient O-grid arcs): pure quads, same faces.
layout_replay_tests(casting SAMPLE casting STEM casting REFERENCE 000 INSTANCES 000 010 032 049 SAME 010 032
  REGEX "loops-6.*loops-6.*layout: 56 nodes \\(16 irregular\\), 128 arcs, 64 patches")
# --layout general (decompose/general): through the transport; --transfer replay refused by region.
add_test(NAME decompose.cli.general_layout_cylinder
  COMMAND $<TARGET_FILE:isoquad> layout ${out}/cylinder.stl -o ${out}/cylinder_general.json --layout general --transfer transport --edge-length 0.1)
set_tests_properties(decompose.cli.general_layout_cylinder PROPERTIES FIXTURES_REQUIRED decompose_shapes
  FIXTURES_SETUP decompose_general_cylinder PASS_REGULAR_EXPRESSION "laid out by the general construction.*16 patches")
add_test(NAME decompose.cli.general_mesh_cylinder
  COMMAND $<TARGET_FILE:isoquad> mesh ${out}/cylinder.stl --layout ${out}/cylinder_general.json -o ${out}/cylinder_general_quads.obj)
set_tests_properties(decompose.cli.general_mesh_cylinder PROPERTIES FIXTURES_REQUIRED "decompose_shapes;decompose_general_cylinder"
  PASS_REGULAR_EXPRESSION " 1.000 ")
add_test(NAME decompose.cli.general_layout_refuses_replay
  COMMAND $<TARGET_FILE:isoquad> layout ${out}/cylinder.stl -o ${out}/cylinder_general_replay.json --layout general --edge-length 0.1)
set_tests_properties(decompose.cli.general_layout_refuses_replay PROPERTIES FIXTURES_REQUIRED decompose_shapes
  PASS_REGULAR_EXPRESSION "region 0: annulus .*: laid out by the general construction: use --transfer transport")
