# Blender (label `blender`): Blender's glTF importer reads the runtime's static and morph GLBs
# as the runtime says (tests/blender/check_glb.py, docs/gltf.md). Optional: Debian's blender
# package costs 528 MB, so CI does not install it and the test reports "skipped" without it.
add_test(NAME blender.reads_runtime_glbs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:isoquad_runtime> ${CMAKE_SOURCE_DIR}/python
          ${CMAKE_CURRENT_SOURCE_DIR}/check_glb.py ${ISOQUAD_TEST_OUT}/runtime/twist.iqrom
          ${ISOQUAD_TEST_OUT}/blender radius=1.8 twist=1.2)
set_tests_properties(blender.reads_runtime_glbs PROPERTIES FIXTURES_REQUIRED runtime_roms
  LABELS "blender;nosan" SKIP_RETURN_CODE 77 TIMEOUT 300)
