# builder/transport: the layout carried onto instances by region-wise disk maps, on generated shapes.
add_executable(test_transport transport_test.cpp region_chart_test.cpp)
target_link_libraries(test_transport PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
target_compile_definitions(test_transport PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}/transport")
gtest_discover_tests(test_transport DISCOVERY_TIMEOUT 30)

# CLI: the coarse T-shape laid out for the transport; two instances meshed from layout.json alone
# (the transport rebuilt from the reference kept in the file), one also writing its layout lines.
set(dir ${ISOQUAD_TEST_OUT}/samples/t_shape)
set(out ${ISOQUAD_TEST_OUT}/transport)
file(MAKE_DIRECTORY ${out})
add_test(NAME transport.cli.tshape_layout
  COMMAND $<TARGET_FILE:isoquad> layout ${dir}/tshape_000.stl --transfer transport -o ${out}/tshape_layout.json)
set_tests_properties(transport.cli.tshape_layout PROPERTIES FIXTURES_REQUIRED sample_t_shape
  FIXTURES_SETUP transport_tshape_layout LABELS nosan PASS_REGULAR_EXPRESSION "instances get the layout by transport")
foreach(i 010 017)
  add_test(NAME transport.cli.tshape_mesh_${i}
    COMMAND $<TARGET_FILE:isoquad> mesh ${dir}/tshape_${i}.stl --layout ${out}/tshape_layout.json -o ${out}/tshape_${i}.obj
            --lines-out ${out}/tshape_${i}_layout.obj)
  set_tests_properties(transport.cli.tshape_mesh_${i} PROPERTIES FIXTURES_REQUIRED "sample_t_shape;transport_tshape_layout"
    FIXTURES_SETUP transport_tshape_mesh LABELS nosan PASS_REGULAR_EXPRESSION " 1\\.000 ")
endforeach()
add_test(NAME transport.cli.tshape_same_faces
  COMMAND ${CMAKE_COMMAND} -DA=${out}/tshape_010.obj -DB=${out}/tshape_017.obj -P ${CMAKE_SOURCE_DIR}/tests/decompose/same_faces.cmake)
set_tests_properties(transport.cli.tshape_same_faces PROPERTIES FIXTURES_REQUIRED transport_tshape_mesh LABELS nosan)
add_test(NAME transport.cli.bad_transfer_refused
  COMMAND $<TARGET_FILE:isoquad> layout ${dir}/tshape_000.stl --transfer teleport -o ${out}/never.json)
set_tests_properties(transport.cli.bad_transfer_refused PROPERTIES FIXTURES_REQUIRED sample_t_shape LABELS nosan
  PASS_REGULAR_EXPRESSION "--transfer must be transport or replay")
add_test(NAME transport.cli.bad_map_strain_refused
  COMMAND $<TARGET_FILE:isoquad> layout ${dir}/tshape_000.stl --transfer transport --map-strain l3 -o ${out}/never.json)
set_tests_properties(transport.cli.bad_map_strain_refused PROPERTIES FIXTURES_REQUIRED sample_t_shape LABELS nosan
  PASS_REGULAR_EXPRESSION "--map-strain must be l2 or l1")
add_test(NAME transport.cli.bad_loop_turn_refused
  COMMAND $<TARGET_FILE:isoquad> layout ${dir}/tshape_000.stl --transfer transport --loop-turn world -o ${out}/never.json)
set_tests_properties(transport.cli.bad_loop_turn_refused PROPERTIES FIXTURES_REQUIRED sample_t_shape LABELS nosan
  PASS_REGULAR_EXPRESSION "--loop-turn must be position or shape")
