# Runtime tests: ROMs are built in test code from analytic quad families (support/), with the
# generated FlatBuffers builder; the real ROM builder is builder/rom.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_library(isoquad_runtime_test_support STATIC
  support/rom_parts.cpp support/rom_fit.cpp support/families.cpp)
target_include_directories(isoquad_runtime_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isoquad_runtime_test_support PUBLIC isoquad_format isoquad_c_api Eigen3::Eigen
  isoquad_runtime_static)

set(RT_OUT ${ISOQUAD_TEST_OUT}/runtime)
file(MAKE_DIRECTORY ${RT_OUT})

add_executable(runtime_tests test_eval.cpp test_uncertainty.cpp test_hostile.cpp test_export.cpp
  test_integrity.cpp test_messages.cpp)
target_link_libraries(runtime_tests PRIVATE isoquad_runtime_test_support isoquad_runtime_static
  TinyGLTF::TinyGLTF GTest::gtest_main Threads::Threads)
target_compile_definitions(runtime_tests PRIVATE ISOQUAD_TEST_OUT="${ISOQUAD_TEST_OUT}")
target_include_directories(runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime)  # checksum.h
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 30 PROPERTIES FIXTURES_SETUP runtime_api_glbs)

add_test(NAME runtime.shared_library_needs_only_libc
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_ldd.sh $<TARGET_FILE:isoquad_runtime>)
if(ISOQUAD_SANITIZE)
  set_tests_properties(runtime.shared_library_needs_only_libc PROPERTIES DISABLED TRUE)
endif()

# Fixture ROM files for the CLI, host example and validator tests.
add_executable(make_test_roms make_test_roms.cpp)
target_link_libraries(make_test_roms PRIVATE isoquad_runtime_test_support)
add_test(NAME runtime.make_test_roms COMMAND make_test_roms ${RT_OUT})
set_tests_properties(runtime.make_test_roms PROPERTIES FIXTURES_SETUP runtime_roms)

set(RT_GLBS)
macro(runtime_cli_test name)
  add_test(NAME runtime.cli.${name} COMMAND $<TARGET_FILE:isoquad> ${ARGN})
  set_tests_properties(runtime.cli.${name} PROPERTIES FIXTURES_REQUIRED runtime_roms)
endmacro()

if(TARGET isoquad)
  runtime_cli_test(info info twist.iqrom)
  set_tests_properties(runtime.cli.info PROPERTIES WORKING_DIRECTORY ${RT_OUT}
    PASS_REGULAR_EXPRESSION "parameters: 2.*radius.*twist.*modes: [0-9]+.*kriging")
  runtime_cli_test(info_json info ${RT_OUT}/twist_q16.iqrom --json)
  set_tests_properties(runtime.cli.info_json PROPERTIES
    PASS_REGULAR_EXPRESSION "\"parameters\": \\[.*\"quantized\": true")
  runtime_cli_test(info_bad_file info ${RT_OUT}/missing.iqrom)
  set_tests_properties(runtime.cli.info_bad_file PROPERTIES WILL_FAIL TRUE)
  runtime_cli_test(eval_glb eval ${RT_OUT}/twist.iqrom --set radius=1.2 --set twist=1.0 -o ${RT_OUT}/cli_single.glb)
  runtime_cli_test(eval_obj eval ${RT_OUT}/cylinder.iqrom --set height=2.5 -o ${RT_OUT}/cli_cylinder.obj)
  runtime_cli_test(eval_morph eval ${RT_OUT}/twist.iqrom --morph-targets --animate twist -o ${RT_OUT}/cli_morph.glb)
  runtime_cli_test(eval_morph_q16 eval ${RT_OUT}/twist_q16.iqrom --morph-targets -o ${RT_OUT}/cli_morph_q16.glb)
  runtime_cli_test(eval_model_frame eval ${RT_OUT}/twist.iqrom --frame model --morph-targets -o ${RT_OUT}/cli_morph_model.glb)
  # Exit code and message together (tests/cli/expect.sh CODE REGEX COMMAND...).
  function(runtime_cli_expect name code regex)
    add_test(NAME runtime.cli.${name} COMMAND sh ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh ${code} ${regex}
             $<TARGET_FILE:isoquad> ${ARGN})
    set_tests_properties(runtime.cli.${name} PROPERTIES FIXTURES_REQUIRED runtime_roms)
  endfunction()
  runtime_cli_expect(eval_unknown_param 2 "no parameter 'nope'. its parameters are radius \\[mm\\] in \\[1, 2\\], twist \\[rad\\] in \\[0, 1.5\\]"
    eval ${RT_OUT}/twist.iqrom --set nope=1 -o ${RT_OUT}/x.glb)
  runtime_cli_expect(eval_far_extrapolation 1
    "error: the result is not finite .*'radius' = 1e\\+40 mm \\(range \\[1, 2\\] mm\\) is too far outside"
    eval ${RT_OUT}/twist.iqrom --set radius=1e40 --range extrapolate -o ${RT_OUT}/cli_far.obj)
  add_test(NAME runtime.cli.eval_far_writes_nothing COMMAND sh -c "! test -e ${RT_OUT}/cli_far.obj")
  set_tests_properties(runtime.cli.eval_far_writes_nothing PROPERTIES DEPENDS runtime.cli.eval_far_extrapolation)
  runtime_cli_expect(eval_range_error 1
    "error: parameter 'height' = 5 mm is outside its range \\[1, 3\\] mm \\(range policy: error\\)"
    eval ${RT_OUT}/cylinder.iqrom --set height=5 --range error -o ${RT_OUT}/x.obj)
  runtime_cli_expect(eval_clamp_warning 0 "warning: clamped into the range: 'height' = 5 mm \\(range \\[1, 3\\] mm\\)"
    eval ${RT_OUT}/cylinder.iqrom --set height=5 -o ${RT_OUT}/cli_clamped.obj)
  runtime_cli_expect(eval_prints_point 0 "^at radius = 1.5 mm, height = 5 mm$"
    eval ${RT_OUT}/cylinder.iqrom --set height=5 -o ${RT_OUT}/cli_clamped.obj)
  runtime_cli_expect(eval_bad_frame 2 "--frame up: expected gltf or model"
    eval ${RT_OUT}/twist.iqrom --frame up -o ${RT_OUT}/x.glb)
  runtime_cli_expect(eval_scale_with_model_frame 2 "--metres-per-unit applies to --frame gltf only"
    eval ${RT_OUT}/twist.iqrom --frame model --metres-per-unit 0.001 -o ${RT_OUT}/x.glb)
  runtime_cli_expect(view_corrupt 1 "twist_corrupt.iqrom: checksum mismatch"
    view ${RT_OUT}/twist_corrupt.iqrom -o ${RT_OUT}/view_corrupt)
  runtime_cli_expect(view_no_output 2 "missing -o DIR" view ${RT_OUT}/twist.iqrom)
  runtime_cli_expect(eval_flag_typo 2 "unknown option --rnage. did you mean --range\\?"
    eval ${RT_OUT}/twist.iqrom --rnage error -o ${RT_OUT}/x.obj)
  runtime_cli_expect(info_integrity 0 "twist.iqrom: isoquad ROM format 1.0, [0-9]+ bytes, CRC-32C verified"
    info ${RT_OUT}/twist.iqrom)
  runtime_cli_expect(info_corrupt 1 "twist_corrupt.iqrom: checksum mismatch \\(CRC-32C stored [0-9a-f]{8}, computed [0-9a-f]{8}\\)"
    info ${RT_OUT}/twist_corrupt.iqrom)
  runtime_cli_expect(eval_old_rom 1 "twist_old.iqrom: no integrity trailer.*older than 1.1.*rebuild it with `isoquad rom`"
    eval ${RT_OUT}/twist_old.iqrom -o ${RT_OUT}/x.obj)
  runtime_cli_test(eval_bad_value eval ${RT_OUT}/twist.iqrom --set radius=abc -o ${RT_OUT}/x.glb)
  set_tests_properties(runtime.cli.eval_bad_value PROPERTIES WILL_FAIL TRUE)
  runtime_cli_test(eval_no_output eval ${RT_OUT}/twist.iqrom)
  set_tests_properties(runtime.cli.eval_no_output PROPERTIES WILL_FAIL TRUE)
  # The OBJ is checked line by line: vertex order and quads as in the ROM.
  add_test(NAME runtime.cli.eval_obj_content COMMAND sh -c
    "grep -c '^v ' ${RT_OUT}/cli_cylinder.obj | grep -qx 80 && grep -c '^f [0-9]* [0-9]* [0-9]* [0-9]*$' ${RT_OUT}/cli_cylinder.obj | grep -qx 64 && head -4 ${RT_OUT}/cli_cylinder.obj | grep -q '^v 1.5 0 0$'")
  set_tests_properties(runtime.cli.eval_obj_content PROPERTIES DEPENDS runtime.cli.eval_obj
    FIXTURES_REQUIRED runtime_roms)
  foreach(t eval_glb eval_morph eval_morph_q16 eval_model_frame)
    set_tests_properties(runtime.cli.${t} PROPERTIES FIXTURES_SETUP runtime_cli_glbs)
  endforeach()
  list(APPEND RT_GLBS ${RT_OUT}/cli_single.glb ${RT_OUT}/cli_morph.glb ${RT_OUT}/cli_morph_q16.glb
       ${RT_OUT}/cli_morph_model.glb)
endif()

if(TARGET iq_host_c)
  add_test(NAME runtime.host_c COMMAND iq_host_c ${RT_OUT}/twist.iqrom twist ${RT_OUT}/host)
  set_tests_properties(runtime.host_c PROPERTIES FIXTURES_REQUIRED runtime_roms
    FIXTURES_SETUP runtime_host_glbs PASS_REGULAR_EXPRESSION "parameter 0: radius.*wrote .*host_morph.glb")
  add_test(NAME runtime.host_c_bad_file COMMAND iq_host_c ${RT_OUT}/missing.iqrom twist ${RT_OUT}/host)
  set_tests_properties(runtime.host_c_bad_file PROPERTIES WILL_FAIL TRUE)
  list(APPEND RT_GLBS ${RT_OUT}/host_sweep_0.glb ${RT_OUT}/host_sweep_4.glb ${RT_OUT}/host_morph.glb)
endif()

# A host holding a ROM open (memory-mapped) while `isoquad rom -o` rewrites that very file: the
# host keeps evaluating the old model, bit for bit, and a fresh open sees the new one.
add_executable(host_holds_rom host_holds_rom.c)
target_link_libraries(host_holds_rom PRIVATE isoquad_runtime)
set_target_properties(host_holds_rom PROPERTIES LINKER_LANGUAGE C C_STANDARD 99)
if(TARGET isoquad)
  set(live_csv ${ISOQUAD_TEST_OUT}/rom_cli/train.csv)
  add_test(NAME runtime.live_rom_first COMMAND $<TARGET_FILE:isoquad> rom ${live_csv} -o ${RT_OUT}/live.iqrom --modes 2 --quiet)
  set_tests_properties(runtime.live_rom_first PROPERTIES FIXTURES_REQUIRED rom_cli FIXTURES_SETUP runtime_live_rom)
  add_test(NAME runtime.host_keeps_rom_while_rewritten
    COMMAND host_holds_rom ${RT_OUT}/live.iqrom $<TARGET_FILE:isoquad> rom ${live_csv} -o ${RT_OUT}/live.iqrom --modes 6 --quiet)
  set_tests_properties(runtime.host_keeps_rom_while_rewritten PROPERTIES FIXTURES_REQUIRED "rom_cli;runtime_live_rom"
    PASS_REGULAR_EXPRESSION "host kept its model \\(2 modes")
endif()

# Khronos glTF-Validator: 0 errors on every GLB kind the runtime writes.
find_program(NODE node)
if(NODE AND EXISTS ${CMAKE_SOURCE_DIR}/tools/node_modules/gltf-validator)
  add_test(NAME runtime.gltf_validator
    COMMAND ${NODE} ${CMAKE_SOURCE_DIR}/tools/validate_gltf.js
            ${RT_OUT}/api_single.glb ${RT_OUT}/api_morph.glb ${RT_GLBS})
  set_tests_properties(runtime.gltf_validator PROPERTIES
    FIXTURES_REQUIRED "runtime_api_glbs;runtime_cli_glbs;runtime_host_glbs")
endif()

# The libFuzzer target's body, replayed without libFuzzer over the fixture ROMs and 800
# deterministic mutations each, so the regular (ASan/UBSan) suite runs it too.
add_executable(fuzz_replay ${CMAKE_SOURCE_DIR}/fuzz/fuzz_load.cpp ${CMAKE_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE isoquad_runtime_static)
add_test(NAME runtime.fuzz_replay COMMAND fuzz_replay 800 ${RT_OUT}/cylinder.iqrom ${RT_OUT}/twist.iqrom
         ${RT_OUT}/twist_q16.iqrom ${RT_OUT}/twist_rbf.iqrom)
set_tests_properties(runtime.fuzz_replay PROPERTIES FIXTURES_REQUIRED runtime_roms)
