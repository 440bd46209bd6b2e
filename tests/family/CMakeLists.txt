# builder/family: params.csv parsing, the family consistency check and candidate layouts on generated meshes.
add_executable(test_family params_csv_test.cpp family_check_test.cpp candidate_layouts_test.cpp)
target_link_libraries(test_family PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
target_compile_definitions(test_family PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}"
  ISOQUAD_TEMPLATES_FILE="${CMAKE_SOURCE_DIR}/builder/decompose/templates/default.json")
gtest_discover_tests(test_family DISCOVERY_TIMEOUT 30)
include(${CMAKE_CURRENT_SOURCE_DIR}/build_tshape.cmake)  # isoquad build/mesh on the coarse T-shape (decompose developer)

# Layouts and quads of generated shapes at scales 2^-40 and 2^40, bit for bit (docs/tolerances.md).
# nosan: 22 layouts and 44 meshings (8 s in Release); the code paths run under the sanitizers elsewhere.
add_executable(test_scale_equivariance scale_equivariance_test.cpp)
target_link_libraries(test_scale_equivariance PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_scale_equivariance DISCOVERY_TIMEOUT 30 PROPERTIES LABELS nosan)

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

# The Slurm route (isoquad plan + a job array) on a single-node cluster that the test starts
# (munged, slurmctld, slurmd as background processes; scripts/setup-debian.sh installs them):
# the same quads and ROM as family.build.tshape_coarse. Label slurm: `ctest -LE slurm` leaves
# it out where Slurm cannot run (not root); it reports skipped (77) when not root.
add_executable(rom_same_model rom_same_model.cpp)
target_link_libraries(rom_same_model PRIVATE isoquad_rom)
add_test(NAME family.slurm.tshape_route
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_route.sh $<TARGET_FILE:isoquad> ${tshape}/params.csv
          ${built} ${built}/tshape.iqrom ${ISOQUAD_TEST_OUT}/family_slurm_tshape $<TARGET_FILE:rom_same_model>)
set_tests_properties(family.slurm.tshape_route PROPERTIES FIXTURES_REQUIRED "sample_t_shape;family_tshape_built"
  LABELS "slurm;nosan" TIMEOUT 1200 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# isoquad plan without a cluster: the job files of a 3-row family (plan reads only the CSV and
# checks that each mesh exists), and its errors.
set(plan_fam ${ISOQUAD_TEST_OUT}/family_plan)
file(MAKE_DIRECTORY ${plan_fam})
file(WRITE ${plan_fam}/params.csv "mesh,a,b\na.stl,0,0\nb.stl,0.5,0.6\nc.stl,1,1\n")
file(WRITE ${plan_fam}/missing.csv "mesh,a,b\na.stl,0,0\nnope.stl,1,1\n")
foreach(m a b c)
  file(TOUCH ${plan_fam}/${m}.stl)
endforeach()
set(EXPECT sh ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
add_test(NAME family.plan.writes_jobs
  COMMAND ${EXPECT} 0 "3 instances, layout on b.stl \\(design centre\\)"
          $<TARGET_FILE:isoquad> plan ${plan_fam}/params.csv -o ${plan_fam}/m.iqrom --quads-out ${plan_fam}/q
          --sbatch --partition=long --unit mm)
set_tests_properties(family.plan.writes_jobs PROPERTIES FIXTURES_SETUP family_plan)
add_test(NAME family.plan.mesh_array
  COMMAND ${EXPECT} 0 "#SBATCH --array=0-2.*#SBATCH --partition=long.*isoquad' mesh \"[$]mesh\" --layout"
          sh -c "tr '\\n' ' ' < ${plan_fam}/q/slurm/mesh.sbatch")
add_test(NAME family.plan.rom_job
  COMMAND ${EXPECT} 0 "rom '${plan_fam}/q/params.csv' -o '${plan_fam}/m.iqrom' --unit 'mm'" cat ${plan_fam}/q/slurm/rom.sbatch)
add_test(NAME family.plan.quads_table
  COMMAND ${EXPECT} 0 "^b.obj,0.5,0.59999999999999998$" cat ${plan_fam}/q/params.csv)
set_tests_properties(family.plan.mesh_array family.plan.rom_job family.plan.quads_table PROPERTIES
  FIXTURES_REQUIRED family_plan)
add_test(NAME family.plan.missing_mesh
  COMMAND ${EXPECT} 1 "missing.csv line 3: mesh 'nope.stl' not found"
          $<TARGET_FILE:isoquad> plan ${plan_fam}/missing.csv -o ${plan_fam}/m.iqrom --quads-out ${plan_fam}/q2)
add_test(NAME family.plan.missing_out COMMAND ${EXPECT} 2 "missing -o" $<TARGET_FILE:isoquad> plan ${plan_fam}/params.csv)
add_test(NAME family.plan.param_global
  COMMAND ${EXPECT} 0 "3 instances"
          $<TARGET_FILE:isoquad> plan ${plan_fam}/params.csv -o ${plan_fam}/m.iqrom --quads-out ${plan_fam}/q3 --param global)
set_tests_properties(family.plan.param_global PROPERTIES FIXTURES_SETUP family_plan_global)
add_test(NAME family.plan.param_global_mesh_array
  COMMAND ${EXPECT} 0 "mesh \"[$]mesh\" --layout .* --param 'global'" cat ${plan_fam}/q3/slurm/mesh.sbatch)
set_tests_properties(family.plan.param_global_mesh_array PROPERTIES FIXTURES_REQUIRED family_plan_global)

# Scale invariance (issue 17 item 3, docs/tolerances.md): the coarse T-shape family written as
# OFF at scales 1e-6, 1 and 1e6
# (scale_family write) and built by replay and by transport: the same layout graph, the same
# faces and the same positions up to the scale (1e-9 of the diagonal), the same ROM mode count
# with its figures as scale_family.cpp states (compare). nosan: 6 builds of 37 meshes, ~6 s each.
add_executable(scale_family scale_family.cpp)
target_link_libraries(scale_family PRIVATE isoquad_mesh isoquad_layout isoquad_quads isoquad_rom isoquad_util)
set(scale_out ${ISOQUAD_TEST_OUT}/family_scale)
foreach(s 1e-6 1 1e6)
  add_test(NAME family.scale.write_${s} COMMAND scale_family write ${tshape}/params.csv ${s} ${scale_out}/in_${s})
  set_tests_properties(family.scale.write_${s} PROPERTIES FIXTURES_REQUIRED sample_t_shape FIXTURES_SETUP family_scale_in_${s} LABELS nosan)
  foreach(t replay transport)
    add_test(NAME family.scale.build_${t}_${s}
      COMMAND $<TARGET_FILE:isoquad> build ${scale_out}/in_${s}/params.csv -o ${scale_out}/${t}_${s}.iqrom
              --quads-out ${scale_out}/${t}_${s} --transfer ${t} --threads 2 --no-distance --quiet)
    set_tests_properties(family.scale.build_${t}_${s} PROPERTIES FIXTURES_REQUIRED family_scale_in_${s}
      FIXTURES_SETUP family_scale_${t}_${s} LABELS nosan TIMEOUT 300)
  endforeach()
endforeach()
foreach(t replay transport)
  foreach(s 1e-6 1e6)
    add_test(NAME family.scale.same_${t}_${s}
      COMMAND scale_family compare ${scale_out}/${t}_1 1 ${scale_out}/${t}_${s} ${s} ${scale_out}/${t}_1.iqrom ${scale_out}/${t}_${s}.iqrom)
    set_tests_properties(family.scale.same_${t}_${s} PROPERTIES FIXTURES_REQUIRED "family_scale_${t}_1;family_scale_${t}_${s}"
      LABELS nosan PASS_REGULAR_EXPRESSION "same up to the scale")
  endforeach()
endforeach()
