# cmake -DPREFIX=dir -DROM=file.iqrom -DWORK=dir -P installed_view.cmake
# The installed CLI writes the web viewer from its own prefix: share/isoquad/viewer holds the
# page, its scripts and the WebAssembly runtime, and `PREFIX/bin/isoquad view` (no
# $ISOQUAD_VIEWER_DIR) copies those files, not the build tree's stage it was built next to. To
# tell the two apart, a marker is appended to the installed viewer.js and looked for in the
# output.
set(share "${PREFIX}/share/isoquad/viewer")
foreach(f index.html viewer.js rom_model.js isoquad_wasm.js three.module.js three.core.js OrbitControls.js)
  if(NOT EXISTS "${share}/${f}")
    message(FATAL_ERROR "${share}/${f} was not installed (is the `viewer` target built?)")
  endif()
endforeach()
string(RANDOM LENGTH 12 token)
set(marker "// installed copy ${token}")
file(APPEND "${share}/viewer.js" "\n${marker}\n")

file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=ISOQUAD_VIEWER_DIR
                        "${PREFIX}/bin/isoquad" view "${ROM}" -o "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed isoquad view failed (${rc}):\n${out}")
endif()
get_filename_component(rom_name "${ROM}" NAME)
foreach(f index.html isoquad_wasm.js ${rom_name})
  if(NOT EXISTS "${WORK}/${f}")
    message(FATAL_ERROR "installed isoquad view wrote no ${WORK}/${f}:\n${out}")
  endif()
endforeach()
file(READ "${WORK}/viewer.js" js)
string(FIND "${js}" "${marker}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${WORK}/viewer.js is not the installed ${share}/viewer.js: the installed CLI took "
                      "the viewer's files from elsewhere (the build tree?)")
endif()
file(READ "${WORK}/index.html" page)
if(NOT page MATCHES "ISOQUAD_CONFIG = [{]\"model\":\"${rom_name}\"")
  message(FATAL_ERROR "${WORK}/index.html does not name the model ${rom_name}")
endif()
message(STATUS "installed isoquad view wrote ${WORK} from ${share}")
