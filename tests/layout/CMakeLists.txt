# Quad layout tests, and the analytic layout fixtures (cube, cylinder, torus, disk, square
# with their exact patch maps) that tests/quads and bench/quads reuse.
find_package(OpenMesh REQUIRED CONFIG)
add_library(isoquad_test_layouts STATIC analytic_layouts.cpp)
target_include_directories(isoquad_test_layouts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isoquad_test_layouts PUBLIC isoquad_layout)

add_executable(test_layout test_layout_checks.cpp test_arc_counts.cpp test_layout_io.cpp)
target_compile_definitions(test_layout PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
target_link_libraries(test_layout PRIVATE isoquad_test_layouts GTest::gtest_main)
gtest_discover_tests(test_layout DISCOVERY_TIMEOUT 30)

# The GLB export passes Khronos' validator (tools/node_modules, installed by setup-debian.sh).
set(_validator ${CMAKE_SOURCE_DIR}/tools/node_modules/gltf-validator)
find_program(ISOQUAD_NODE node)
add_executable(write_layout_glb write_layout_glb.cpp)
target_link_libraries(write_layout_glb PRIVATE isoquad_test_layouts)
if(ISOQUAD_NODE AND EXISTS ${_validator})
  add_test(NAME layout_glb_passes_gltf_validator
           COMMAND sh -c "\"$1\" \"$2\" && \"$3\" \"$4\" \"$5\" \"$2/layout_cube.glb\" \"$2/layout_disk.glb\""
                   sh $<TARGET_FILE:write_layout_glb> ${ISOQUAD_TEST_OUT} ${ISOQUAD_NODE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js ${_validator})
endif()
