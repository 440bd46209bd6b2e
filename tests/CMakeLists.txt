# GoogleTest + CTest. One folder per builder/runtime area, each with its own CMakeLists.txt.
find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests write generated fixtures and outputs.
set(ISOQUAD_TEST_OUT ${CMAKE_BINARY_DIR}/test_out)
file(MAKE_DIRECTORY ${ISOQUAD_TEST_OUT})

foreach(area support util cli mesh design samples surface decompose layout transport field param quads rom family report runtime
             packaging python browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
