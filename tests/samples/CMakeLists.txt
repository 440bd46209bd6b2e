# Sample families: each coarse family is generated with gmsh/OpenCASCADE into the test
# scratch dir, then checked twice: by an independent python topology/feature check of the
# STL files, and by `isoquad inspect --family ... --json` (skipped while it is a placeholder).
# All labelled nosan: python and gmsh gain nothing from a sanitizer build, and inspecting
# ~40-70 meshes in a Debug+ASan build takes minutes.
find_program(ISOQUAD_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's gmsh module
if(NOT ISOQUAD_DEBIAN_PYTHON)
  message(STATUS "tests/samples: /usr/bin/python3 not found, sample family tests disabled")
  return()
endif()

set(samples ${CMAKE_SOURCE_DIR}/samples)

# The three tests of one family: generate (fixture FIXTURE), python check, inspect check.
# TOPOLOGY: genus boundaries sharp-curves corners; TIMEOUTS: of the generation and the inspect
# check; GENERATE_ARGS / CHECK_ARGS: extra arguments of the family script and check_family.py.
function(add_family_tests name script out fixture)
  cmake_parse_arguments(arg "" "" "TOPOLOGY;TIMEOUTS;GENERATE_ARGS;CHECK_ARGS" ${ARGN})
  list(GET arg_TIMEOUTS 0 generate_timeout)
  list(GET arg_TIMEOUTS 1 inspect_timeout)
  list(GET arg_TOPOLOGY 0 genus)
  list(GET arg_TOPOLOGY 1 bounds)
  list(GET arg_TOPOLOGY 2 curves)
  list(GET arg_TOPOLOGY 3 corners)
  add_test(NAME ${name}.generate_coarse
    COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${script} --coarse ${arg_GENERATE_ARGS} --out ${out})
  set_tests_properties(${name}.generate_coarse PROPERTIES
    FIXTURES_SETUP ${fixture} LABELS nosan TIMEOUT ${generate_timeout})
  add_test(NAME ${name}.python_topology
    COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/common/check_family.py ${out}
            --genus ${genus} --boundaries ${bounds} --feature-curves ${curves} --feature-corners ${corners}
            ${arg_CHECK_ARGS})
  set_tests_properties(${name}.python_topology PROPERTIES
    FIXTURES_REQUIRED ${fixture} LABELS nosan PASS_REGULAR_EXPRESSION "all consistent"
    FAIL_REGULAR_EXPRESSION "FAIL")
  add_test(NAME ${name}.inspect_family
    COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_inspect.py
            $<TARGET_FILE:isoquad> ${out}/params.csv
            --genus ${genus} --boundaries ${bounds} --curves ${curves} --corners ${corners})
  set_tests_properties(${name}.inspect_family PROPERTIES
    FIXTURES_REQUIRED ${fixture} LABELS nosan SKIP_RETURN_CODE 77 TIMEOUT ${inspect_timeout})
endfunction()

# family script (under samples/) genus boundaries sharp-curves corners
set(families
  "t_shape:t_shape/t_shape:0:3:1:0"
  "t_shape_fillet:t_shape/t_shape_fillet:0:3:0:0"
  "casting:casting/casting:5:0:14:0"
  "plate:plate/plate:2:0:16:8"
  "ventricle:ventricle/ventricle:0:1:0:0"
  "ventricle_twist:ventricle/ventricle_twist:0:1:0:0"
  "affine:affine/affine:2:0:16:8")
foreach(row IN LISTS families)
  string(REPLACE ":" ";" entry "${row}")
  list(POP_FRONT entry fam script)
  add_family_tests(samples.${fam} ${samples}/${script}.py ${ISOQUAD_TEST_OUT}/samples/${fam} sample_${fam}
    TOPOLOGY ${entry} TIMEOUTS 300 600)
endforeach()

# The corpus of part families (samples/corpus/families.txt: name, script, genus, boundaries,
# sharp curves, corners): each generated coarse with its first 2 design points and first
# validation point only (a few seconds each), checked by the python topology check (with every
# landmark within half an edge of its mesh) and by `isoquad inspect --family`. Whether they
# build is measured by samples/corpus/build_corpus.py (docs/corpus.md), not tested: most do not.
file(STRINGS ${samples}/corpus/families.txt corpus_rows REGEX "^[a-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${samples}/corpus/families.txt)
foreach(row IN LISTS corpus_rows)
  string(REGEX REPLACE " +" ";" entry "${row}")
  list(POP_FRONT entry fam script)
  add_family_tests(samples.corpus.${fam} ${samples}/corpus/${script} ${ISOQUAD_TEST_OUT}/samples/corpus/${fam}
    corpus_${fam} TOPOLOGY ${entry} TIMEOUTS 120 120 GENERATE_ARGS --only 2 --jobs 1
    CHECK_ARGS --landmark-tolerance 0.5)
endforeach()

# The landmark check must be able to fail: no landmark lies exactly (0 edge lengths) on the nut's facets.
add_test(NAME samples.corpus.landmark_check_rejects
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/common/check_family.py ${ISOQUAD_TEST_OUT}/samples/corpus/hex_nut
          --genus 1 --boundaries 0 --feature-curves 20 --feature-corners 12 --landmark-tolerance 0)
set_tests_properties(samples.corpus.landmark_check_rejects PROPERTIES
  FIXTURES_REQUIRED corpus_hex_nut LABELS nosan PASS_REGULAR_EXPRESSION "FAIL .*: landmark [a-z0-9_]+ lies ")

# How build_corpus.py reads a measure_family.sh run into the docs/corpus.md table (canned files).
add_test(NAME samples.corpus.table_parse
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_parse_test.py)
set_tests_properties(samples.corpus.table_parse PROPERTIES LABELS nosan
  PASS_REGULAR_EXPRESSION "corpus parse ok" FAIL_REGULAR_EXPRESSION "FAIL")

# A gmsh worker that dies (a crash inside OpenCASCADE) stops the family script with a message
# naming where, instead of hanging the process pool (the timeout fails the test if it hangs).
add_test(NAME samples.family_worker_death_is_named
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/dying_family/dying_family.py --jobs 2
          --out ${ISOQUAD_TEST_OUT}/samples/dying)
set_tests_properties(samples.family_worker_death_is_named PROPERTIES LABELS nosan TIMEOUT 120
  PASS_REGULAR_EXPRESSION "a gmsh worker died \\(a crash inside gmsh/OpenCASCADE\\) while meshing one of the instances from dying_00[0-2].stl on")

# Both checks must be able to fail: the plate checked against a wrong genus.
set(plate_out ${ISOQUAD_TEST_OUT}/samples/plate)
add_test(NAME samples.plate.python_topology_rejects_wrong_genus
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/common/check_family.py ${plate_out}
          --genus 1 --boundaries 0 --feature-curves 16 --feature-corners 8)
set_tests_properties(samples.plate.python_topology_rejects_wrong_genus PROPERTIES
  FIXTURES_REQUIRED sample_plate LABELS nosan PASS_REGULAR_EXPRESSION "genus 2 boundaries 0, expected genus 1")
add_test(NAME samples.plate.inspect_rejects_wrong_genus
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_inspect.py
          $<TARGET_FILE:isoquad> ${plate_out}/params.csv --genus 1 --boundaries 0 --curves 16 --corners 8)
set_tests_properties(samples.plate.inspect_rejects_wrong_genus PROPERTIES
  FIXTURES_REQUIRED sample_plate LABELS nosan SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "components/genus/boundaries \\(1, 2, 0\\), expected \\(1, 1, 0\\)")

# The affine family (exact vertex analogy): every A stored and equal to its parameters' matrix,
# each mesh A times the base plate, and every instance triangulated on its own. On the coarse
# family, on a 13-instance one (the centre, each parameter alone at both ends, four pairs: what
# samples/affine/check_drift.sh builds), and the check must be able to fail.
set(affine_small ${ISOQUAD_TEST_OUT}/samples/affine_small)
add_test(NAME samples.affine.check_files
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/affine/check_affine.py ${ISOQUAD_TEST_OUT}/samples/affine --instances 41)
set_tests_properties(samples.affine.check_files PROPERTIES
  FIXTURES_REQUIRED sample_affine LABELS nosan PASS_REGULAR_EXPRESSION "affine family ok" FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME samples.affine.check_rejects_wrong_count
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/affine/check_affine.py ${ISOQUAD_TEST_OUT}/samples/affine --instances 40)
set_tests_properties(samples.affine.check_rejects_wrong_count PROPERTIES
  FIXTURES_REQUIRED sample_affine LABELS nosan PASS_REGULAR_EXPRESSION "FAIL: .*: 41 instances, expected 40")
add_test(NAME samples.affine.generate_small
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/affine/affine.py --coarse --rows 0,1,2,5,6,9,13,14,16,25,26,29,36 --out ${affine_small})
set_tests_properties(samples.affine.generate_small PROPERTIES
  FIXTURES_SETUP sample_affine_small LABELS nosan TIMEOUT 120)
add_test(NAME samples.affine.check_small
  COMMAND ${ISOQUAD_DEBIAN_PYTHON} ${samples}/affine/check_affine.py ${affine_small} --instances 13)
set_tests_properties(samples.affine.check_small PROPERTIES
  FIXTURES_REQUIRED sample_affine_small LABELS nosan PASS_REGULAR_EXPRESSION "affine family ok" FAIL_REGULAR_EXPRESSION "FAIL")

# Vertex analogy through the transport on the 13-instance coarse affine family, end to end
# (check_drift.sh: generate, build with --transfer transport, affine_drift). A regression bound:
# measured 2.76 edge lengths max (mean 0.18) on 2026-12-22 at coarse size, where one input edge
# spans several quad edges; the issue's 1.0 holds on the full family (0.97, docs/layout.md).
if(ISOQUAD_BUILD_BENCH)  # affine_drift is a bench program
  add_test(NAME samples.affine.transport_drift
    COMMAND bash ${samples}/affine/check_drift.sh ${CMAKE_BINARY_DIR} 3.0 ${ISOQUAD_TEST_OUT}/samples/affine_drift_transport
            -- --transfer transport)
  set_tests_properties(samples.affine.transport_drift PROPERTIES LABELS nosan TIMEOUT 300 PASS_REGULAR_EXPRESSION "affine drift max")
endif()
