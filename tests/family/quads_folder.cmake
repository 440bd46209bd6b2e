# cmake -DISOQUAD=... -DIN=<make_family_inputs dir> -DOUT=<scratch dir> -P quads_folder.cmake
# A build's quads folder as a unit, step by step: a failed instance is named in manifest.json and
# `isoquad rom` refuses the folder's table (unless --allow-failed); a file changed since the build
# is refused; a folder that is not an earlier build's is never replaced; a rebuild leaves no file
# of the earlier build behind.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(step code regex)
  execute_process(COMMAND ${ISOQUAD} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL code OR NOT out MATCHES "${regex}")
    message(FATAL_ERROR "isoquad ${ARGN}\nexit ${rc} (expected ${code}), output does not match /${regex}/ or the code differs:\n${out}")
  endif()
endfunction()

set(q ${OUT}/fq)
step(1 "1 of 6 instances failed; no ROM written" build ${IN}/failing.csv -o ${OUT}/f.iqrom --quads-out ${q} --quiet --edge-length 0.1)
if(EXISTS ${OUT}/f.iqrom OR NOT EXISTS ${q}/manifest.json)
  message(FATAL_ERROR "a ROM was written, or the quads folder has no manifest")
endif()
file(READ ${q}/manifest.json manifest)
string(JSON failed GET "${manifest}" failed 0 mesh)
if(NOT failed STREQUAL "degenerate.obj")
  message(FATAL_ERROR "manifest.json does not name the failed instance: ${manifest}")
endif()
step(1 "instance degenerate.obj \\(line 4 of [^)]*failing.csv\\) failed in the build and is missing from this table: [^\n]*zero-area"
     rom ${q}/params.csv -o ${OUT}/f.iqrom --quiet)
step(0 "5 instances failed|1 instances failed in the build and are left out" rom ${q}/params.csv -o ${OUT}/f.iqrom --quiet --allow-failed)

file(APPEND ${q}/disk_00.obj "# edited\n")
step(1 "line 2 \\(disk_00.obj\\): [0-9]+ bytes, manifest.json says [0-9]+ \\(changed since the build\\)"
     rom ${q}/params.csv -o ${OUT}/f.iqrom --quiet --allow-failed)

file(MAKE_DIRECTORY ${OUT}/mine)
file(WRITE ${OUT}/mine/notes.txt "not isoquad's")
step(1 "mine: exists and is not a quads folder of an earlier build" build ${IN}/disks/params.csv -o ${OUT}/d.iqrom --quads-out ${OUT}/mine --quiet)
if(NOT EXISTS ${OUT}/mine/notes.txt)
  message(FATAL_ERROR "a folder that was not a build's was replaced")
endif()

file(WRITE ${q}/stale.obj "v 0 0 0\n")
step(0 "identical connectivity across 12 instances" build ${IN}/disks/params.csv -o ${OUT}/d.iqrom --quads-out ${q} --quiet --edge-length 0.1)
file(GLOB left RELATIVE ${q} ${q}/*)
list(SORT left)
list(JOIN left " " left)
set(want "build_report.json disk_00.obj disk_01.obj disk_02.obj disk_03.obj disk_04.obj disk_05.obj disk_06.obj disk_07.obj disk_08.obj disk_09.obj disk_10.obj disk_11.obj layout.json manifest.json params.csv")
if(NOT left STREQUAL want)
  message(FATAL_ERROR "after the rebuild the folder holds: ${left}\nexpected: ${want}")
endif()
file(GLOB hidden ${OUT}/.*)
if(hidden)
  message(FATAL_ERROR "temporaries or staging folders left: ${hidden}")
endif()
step(0 "12 snapshots" rom ${q}/params.csv -o ${OUT}/d2.iqrom --quiet)
