# GoogleTest + CTest. One folder per builder/runtime area, each with its own CMakeLists.txt.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests write generated fixtures and outputs.
set(ISOQUAD_TEST_OUT ${CMAKE_BINARY_DIR}/test_out)
file(MAKE_DIRECTORY ${ISOQUAD_TEST_OUT})

# The wasm build is the optional `viewer` target, outside `all`; this fixture builds it
# (incremental: a no-op when up to date) for the browser and packaging tests that need it.
if(ISOQUAD_HAVE_VIEWER)
  add_test(NAME viewer.build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target viewer)
  set_tests_properties(viewer.build PROPERTIES FIXTURES_SETUP viewer_files LABELS nosan TIMEOUT 900)
endif()

foreach(area support util cli mesh design samples surface decompose layout transport field param quads rom family report runtime
             packaging python browser blender)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
