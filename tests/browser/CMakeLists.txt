# Browser tests (label `browser`): the runtime's GLBs read by three.js, and the web viewer, in
# headless Chromium (Debian's /usr/bin/chromium through tools/node_modules/playwright-core).
# Skipped, with a note, when Chromium or the npm tools are absent: `ctest -LE browser` also
# leaves them out. Labelled nosan as well: they test JavaScript and WebAssembly, not native code.
find_program(ISOQUAD_CHROMIUM chromium)
find_program(NODE node)
set(_modules ${CMAKE_SOURCE_DIR}/tools/node_modules)
if(NOT ISOQUAD_CHROMIUM OR NOT NODE OR NOT EXISTS ${_modules}/playwright-core OR NOT EXISTS ${_modules}/three
   OR NOT TARGET isoquad)
  message(STATUS "browser tests: skipped (need chromium, node, tools/node_modules/{playwright-core,three}, the CLI)")
  return()
endif()
set(BR_OUT ${ISOQUAD_TEST_OUT}/browser)
set(RT_OUT ${ISOQUAD_TEST_OUT}/runtime)

add_test(NAME browser.three_reads_runtime_glbs
  COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/three_glb_test.js $<TARGET_FILE:isoquad> ${RT_OUT}/twist.iqrom
          ${BR_OUT}/gltf radius=1.8 twist=1.2)
set_tests_properties(browser.three_reads_runtime_glbs PROPERTIES FIXTURES_REQUIRED runtime_roms
  LABELS "browser;nosan" TIMEOUT 300 ENVIRONMENT ISOQUAD_CHROMIUM=${ISOQUAD_CHROMIUM})

if(ISOQUAD_HAVE_VIEWER)
  # viewer_files: the `viewer` target, built by the test viewer.build (tests/CMakeLists.txt).
  add_test(NAME browser.viewer_matches_runtime
    COMMAND ${NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.js $<TARGET_FILE:isoquad> ${RT_OUT}/twist.iqrom ${BR_OUT}/viewer)
  set_tests_properties(browser.viewer_matches_runtime PROPERTIES FIXTURES_REQUIRED "runtime_roms;viewer_files"
    LABELS "browser;nosan" TIMEOUT 600 ENVIRONMENT ISOQUAD_CHROMIUM=${ISOQUAD_CHROMIUM})
else()
  message(STATUS "browser tests: no viewer test (no `viewer` target: emscripten missing)")
endif()
