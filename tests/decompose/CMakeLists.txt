# builder/decompose (+ param, family build_*): templates, feature regions, smooth-pant and
# replay tests on generated shapes; CLI tests on them.
add_executable(test_decompose templates_test.cpp regions_test.cpp pant_layout_test.cpp direct_layouts_test.cpp)
target_link_libraries(test_decompose PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
target_compile_definitions(test_decompose PRIVATE
  ISOQUAD_TEMPLATES_FILE="${CMAKE_SOURCE_DIR}/builder/decompose/templates/default.json"
  ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
gtest_discover_tests(test_decompose DISCOVERY_TIMEOUT 30)

# CLI: layout on a smooth pant, replay on a stretched one (same connectivity), refusal of a cylinder.
set(out ${ISOQUAD_TEST_OUT}/decompose)
file(MAKE_DIRECTORY ${out})
add_executable(decompose_write_shapes write_shapes.cpp)
target_link_libraries(decompose_write_shapes PRIVATE isoquad_test_shapes)
add_test(NAME decompose.cli.write_shapes COMMAND decompose_write_shapes ${out})
set_tests_properties(decompose.cli.write_shapes PROPERTIES FIXTURES_SETUP decompose_shapes)
add_test(NAME decompose.cli.layout_pants
  COMMAND $<TARGET_FILE:isoquad> layout ${out}/pants.stl -o ${out}/pants_layout.json --edge-length 0.05 --lines-out ${out}/pants_layout.obj --quiet)
set_tests_properties(decompose.cli.layout_pants PROPERTIES FIXTURES_REQUIRED decompose_shapes
  FIXTURES_SETUP decompose_pants_layout PASS_REGULAR_EXPRESSION "region 0: pant .*6 patches")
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
add_test(NAME decompose.cli.mesh_needs_layout COMMAND $<TARGET_FILE:isoquad> mesh ${out}/pants.stl -o x.obj)
set_tests_properties(decompose.cli.mesh_needs_layout PROPERTIES PASS_REGULAR_EXPRESSION "missing --layout")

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
# Timed handle loops on real files (not a test: the family data lives outside the tree).
add_executable(handle_loops_measure handle_loops_measure.cpp)
target_link_libraries(handle_loops_measure PRIVATE isoquad_decompose)
