# builder/report: the rasteriser, charts and PNG files on known scenes; `isoquad report` on the
# coarse T-shape build of tests/family (its fixture) and on bad folders.
add_executable(test_report raster_test.cpp chart_test.cpp stb_image_impl.cpp)
target_link_libraries(test_report PRIVATE isoquad_report GTest::gtest_main)
gtest_discover_tests(test_report DISCOVERY_TIMEOUT 30)

# `isoquad report` on the coarse T-shape build of tests/family (fixture family_tshape_built, its
# ROM and the validation instance family.build.tshape_validation_mesh meshes): every picture a
# PNG with content, the sections the page must have. nosan: reads the 37-instance build.
add_executable(check_report_page check_report_page.cpp stb_image_impl.cpp)
set(tshape ${ISOQUAD_TEST_OUT}/samples/t_shape)
set(built ${ISOQUAD_TEST_OUT}/family_build_tshape)
set(report_out ${ISOQUAD_TEST_OUT}/report)
file(MAKE_DIRECTORY ${report_out})
add_test(NAME report.tshape_coarse_page
  COMMAND ${CMAKE_COMMAND} -DISOQUAD=$<TARGET_FILE:isoquad> -DCHECK=$<TARGET_FILE:check_report_page>
          -DQUADS=${built} -DROM=${built}/tshape.iqrom -DOUT=${report_out}/tshape -DMIN_PICTURES=12
          "-DTEXTS=Layout on the reference;worst scaled Jacobian;Validation on 1 held-out instances;leave-one-out error;Timings and memory;peak memory"
          -DVAL_SOURCE=${tshape}/validation/params.csv -DVAL_MESH=tshape_val_001.stl -DVAL_OBJ=${built}/val_001.obj
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report_page.cmake)
set_tests_properties(report.tshape_coarse_page PROPERTIES FIXTURES_REQUIRED "sample_t_shape;family_tshape_built;family_tshape_val"
  LABELS nosan TIMEOUT 300)

# isoquad build --report on the generated 12-disk family (tests/family's family_inputs): the page
# gets every instance's leave-one-out error and the ROM fit's time.
set(disks ${ISOQUAD_TEST_OUT}/family_inputs/disks)
add_test(NAME report.build_writes_page
  COMMAND $<TARGET_FILE:isoquad> build ${disks}/params.csv -o ${report_out}/disks.iqrom --quads-out ${report_out}/disks_quads
          --edge-length 0.1 --report ${report_out}/disks --quiet)
set_tests_properties(report.build_writes_page PROPERTIES FIXTURES_REQUIRED family_inputs FIXTURES_SETUP report_disks
  LABELS nosan TIMEOUT 300 PASS_REGULAR_EXPRESSION "identical connectivity across 12 instances")
add_test(NAME report.build_page_has_loo_and_rom_time
  COMMAND check_report_page ${report_out}/disks/report.html 12 "<th>LOO rms</th>" "<td class=\"l\">rom</td>")
set_tests_properties(report.build_page_has_loo_and_rom_time PROPERTIES FIXTURES_REQUIRED report_disks LABELS nosan
  PASS_REGULAR_EXPRESSION "report page ok")

# Bad inputs: named, exit 1 (2 for a bad command line), nothing written.
set(EXPECT sh ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
file(MAKE_DIRECTORY ${report_out}/plain_folder)
file(MAKE_DIRECTORY ${report_out}/bad_manifest)
file(WRITE ${report_out}/bad_manifest/manifest.json "{ not json")
file(WRITE ${report_out}/a_file.txt "x")
add_test(NAME report.missing_folder
  COMMAND ${EXPECT} 1 "isoquad report: error: ${report_out}/nope: no such folder" $<TARGET_FILE:isoquad> report ${report_out}/nope -o ${report_out}/o1)
add_test(NAME report.not_a_folder
  COMMAND ${EXPECT} 1 "a_file.txt: not a folder" $<TARGET_FILE:isoquad> report ${report_out}/a_file.txt -o ${report_out}/o2)
add_test(NAME report.not_a_quads_folder
  COMMAND ${EXPECT} 1 "plain_folder: not a quads folder of an isoquad build \\(no manifest.json" $<TARGET_FILE:isoquad> report ${report_out}/plain_folder -o ${report_out}/o3)
add_test(NAME report.bad_manifest
  COMMAND ${EXPECT} 1 "bad_manifest/manifest.json" $<TARGET_FILE:isoquad> report ${report_out}/bad_manifest -o ${report_out}/o4)
add_test(NAME report.missing_out
  COMMAND ${EXPECT} 2 "missing -o OUT_DIR" $<TARGET_FILE:isoquad> report ${report_out}/plain_folder)
add_test(NAME report.rom_of_another_family
  COMMAND ${EXPECT} 1 "disks.iqrom: has [0-9]+ vertices and [0-9]+ quads, the meshes of .* have [0-9]+ and [0-9]+: not the ROM of this build"
          $<TARGET_FILE:isoquad> report ${built} --rom ${report_out}/disks.iqrom -o ${report_out}/o5)
set_tests_properties(report.rom_of_another_family PROPERTIES FIXTURES_REQUIRED "family_tshape_built;report_disks" LABELS nosan)
