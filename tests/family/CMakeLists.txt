# builder/family: params.csv parsing and the family consistency check on generated meshes.
add_executable(test_family params_csv_test.cpp family_check_test.cpp)
target_link_libraries(test_family PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_family DISCOVERY_TIMEOUT 30)
include(${CMAKE_CURRENT_SOURCE_DIR}/build_tshape.cmake)  # isoquad build/mesh on the coarse T-shape (decompose developer)

# The first pass over a family table (every problem named before any meshing) and a build that is
# killed at many moments: generated disks (make_family_inputs), the CLI.
add_executable(family_make_inputs make_family_inputs.cpp)
target_link_libraries(family_make_inputs PRIVATE isoquad_test_shapes)
set(inputs ${ISOQUAD_TEST_OUT}/family_inputs)
add_test(NAME family.inputs.generate COMMAND family_make_inputs ${inputs} 12)
set_tests_properties(family.inputs.generate PROPERTIES FIXTURES_SETUP family_inputs)
# Every problem of a bad table named at once, exit 1, nothing meshed (no quads folder created).
set(problems
  "8 problems found in the first pass \\(nothing was meshed or fitted\\)"
  "column 4 \\(c\\): every row has 1: a constant parameter"
  "line 4 \\(disks/disk_02.stl\\): the same parameter point as line 3 \\(disks/disk_01.stl\\) \\(a=0.5, b=0.2, c=1\\)"
  "line 5 \\(disks/disk_00.stl\\): the same mesh file as line 2 \\(disks/disk_00.stl\\)"
  "line 7 \\(b/part.stl\\): writes part.obj, as does line 6 \\(a/part.stl\\)"
  "line 8 \\(missing.stl\\): [^\n]*missing.stl: no such file"
  "line 9 \\(torus.stl\\): euler characteristic 0, line 2 \\(disks/disk_00.stl\\) has 1"
  "line 9 \\(torus.stl\\): boundary loops 0, line 2 \\(disks/disk_00.stl\\) has 1"
  "line 10 \\(truncated.stl\\): [^\n]*truncated binary STL")
add_test(NAME family.inputs.build_lists_every_problem
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:isoquad>;build;${inputs}/bad.csv;-o;${inputs}/bad.iqrom;--quads-out;${inputs}/bad_quads;--quiet"
          -DCODE=1 "-DLINES=${problems}" -DABSENT=${inputs}/bad_quads -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_lines.cmake)
set_tests_properties(family.inputs.build_lists_every_problem PROPERTIES FIXTURES_REQUIRED family_inputs)
# `isoquad rom` runs the same first pass on its table (not the output names: it writes none).
add_test(NAME family.inputs.rom_lists_every_problem
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:isoquad>;rom;${inputs}/bad.csv;-o;${inputs}/bad.iqrom;--quiet"
          -DCODE=1 "-DLINES=4 problems found in the first pass;column 4 \\(c\\): every row has 1;line 8 \\(missing.stl\\)"
          -DABSENT=${inputs}/bad.iqrom -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_lines.cmake)
set_tests_properties(family.inputs.rom_lists_every_problem PROPERTIES FIXTURES_REQUIRED family_inputs)
# `isoquad inspect --family` lists the table's own problems too (and is then not consistent).
add_test(NAME family.inputs.inspect_lists_table_problems
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:isoquad>;inspect;--family;${inputs}/bad.csv"
          -DCODE=1 "-DLINES=bad.csv: column 4 \\(c\\): every row has 1;bad.csv: line 7 \\(b/part.stl\\): writes part.obj;NOT consistent"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_lines.cmake)
set_tests_properties(family.inputs.inspect_lists_table_problems PROPERTIES FIXTURES_REQUIRED family_inputs)
# Builds of the disk family killed (SIGTERM, SIGINT, SIGKILL) at 12 moments spread over every
# stage: every file under a final name complete and from one run (kill_build.py says how).
find_program(ISOQUAD_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ISOQUAD_PYTHON3)
  add_test(NAME family.build.killed_leaves_no_partial_file
    COMMAND ${ISOQUAD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/kill_build.py $<TARGET_FILE:isoquad>
            ${inputs}/disks/params.csv ${ISOQUAD_TEST_OUT}/family_kill)
  set_tests_properties(family.build.killed_leaves_no_partial_file PROPERTIES FIXTURES_REQUIRED family_inputs
    LABELS nosan TIMEOUT 300 PASS_REGULAR_EXPRESSION "kill test ok")
endif()
# The quads folder as a unit: failed instances named and refused by rom, edits and foreign
# folders refused, no stale file after a rebuild (quads_folder.cmake says each step).
add_test(NAME family.build.quads_folder_is_one_build
  COMMAND ${CMAKE_COMMAND} -DISOQUAD=$<TARGET_FILE:isoquad> -DIN=${inputs} -DOUT=${ISOQUAD_TEST_OUT}/family_quads_folder
          -P ${CMAKE_CURRENT_SOURCE_DIR}/quads_folder.cmake)
set_tests_properties(family.build.quads_folder_is_one_build PROPERTIES FIXTURES_REQUIRED family_inputs LABELS nosan TIMEOUT 300)
