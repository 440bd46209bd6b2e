# builder/family: params.csv parsing and the family consistency check on generated meshes.
add_executable(test_family params_csv_test.cpp family_check_test.cpp)
target_link_libraries(test_family PRIVATE isoquad_family isoquad_test_shapes GTest::gtest_main)
gtest_discover_tests(test_family DISCOVERY_TIMEOUT 30)
include(${CMAKE_CURRENT_SOURCE_DIR}/build_tshape.cmake)  # isoquad build/mesh on the coarse T-shape (decompose developer)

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
