# isoquad build / mesh on the coarse T-shape family (fixture sample_t_shape from tests/samples):
# layout on the design centre, quads for all 37 instances with identical connectivity, the ROM;
# a validation instance meshed alone with the family's layout.json gets the same faces, and
# its quality report meets the targets (checked by check_quality.cmake). nosan: ~40 meshes.
set(tshape ${ISOQUAD_TEST_OUT}/samples/t_shape)
set(built ${ISOQUAD_TEST_OUT}/family_build_tshape)
add_test(NAME family.build.tshape_coarse
  COMMAND $<TARGET_FILE:isoquad> build ${tshape}/params.csv -o ${built}/tshape.iqrom --quads-out ${built} --threads 2 --quiet)
set_tests_properties(family.build.tshape_coarse PROPERTIES FIXTURES_REQUIRED sample_t_shape
  FIXTURES_SETUP family_tshape_built LABELS nosan TIMEOUT 600
  PASS_REGULAR_EXPRESSION "identical connectivity across 37 instances; ROM: [0-9]+ modes")
add_test(NAME family.build.tshape_validation_mesh
  COMMAND $<TARGET_FILE:isoquad> mesh ${tshape}/validation/tshape_val_001.stl --layout ${built}/layout.json
          -o ${built}/val_001.obj --report-json --quiet)
set_tests_properties(family.build.tshape_validation_mesh PROPERTIES FIXTURES_REQUIRED "sample_t_shape;family_tshape_built"
  FIXTURES_SETUP family_tshape_val LABELS nosan PASS_REGULAR_EXPRESSION "\"pure_quad_ratio\":1.0")
add_test(NAME family.build.tshape_validation_same_faces
  COMMAND ${CMAKE_COMMAND} -DA=${built}/tshape_000.obj -DB=${built}/val_001.obj
          -P ${CMAKE_SOURCE_DIR}/tests/decompose/same_faces.cmake)
set_tests_properties(family.build.tshape_validation_same_faces PROPERTIES
  FIXTURES_REQUIRED "family_tshape_built;family_tshape_val" LABELS nosan)
add_test(NAME family.build.tshape_validation_quality
  COMMAND ${CMAKE_COMMAND} -DMESH=$<TARGET_FILE:isoquad> -DIN=${tshape}/validation/tshape_val_002.stl
          -DLAYOUT=${built}/layout.json -DOUT=${built}/val_002.obj -P ${CMAKE_CURRENT_LIST_DIR}/build_check_quality.cmake)
set_tests_properties(family.build.tshape_validation_quality PROPERTIES
  FIXTURES_REQUIRED "sample_t_shape;family_tshape_built" LABELS nosan)
# A mesh of another family (a smooth pant has no sharp curve) is refused, named.
add_test(NAME family.build.tshape_replay_refuses_pants
  COMMAND $<TARGET_FILE:isoquad> mesh ${ISOQUAD_TEST_OUT}/decompose/pants.stl --layout ${built}/layout.json -o ${built}/p.obj --quiet)
set_tests_properties(family.build.tshape_replay_refuses_pants PROPERTIES
  FIXTURES_REQUIRED "family_tshape_built;decompose_shapes" LABELS nosan
  PASS_REGULAR_EXPRESSION "pants.stl: layout replay failed: sharp features differ from the reference.s: the reference.s sharp closed curve [^\n]* has no sharp curve of this instance")
# The quads folder's params.csv refits the ROM without remeshing, here with 16-bit modes.
add_test(NAME family.build.tshape_rom_from_quads_dir
  COMMAND $<TARGET_FILE:isoquad> rom ${built}/params.csv -o ${built}/tshape_q16.iqrom --quantize16 --modes 8 --quiet)
set_tests_properties(family.build.tshape_rom_from_quads_dir PROPERTIES
  FIXTURES_REQUIRED family_tshape_built LABELS nosan PASS_REGULAR_EXPRESSION "37 snapshots")
