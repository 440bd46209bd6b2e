# The web viewer (docs/viewer.md). `cmake --build build --target viewer` compiles the runtime to
# WebAssembly with emscripten (a separate CMake project in wasm/, configured by emcmake) and
# stages the page, the wasm runtime and three.js into ${CMAKE_BINARY_DIR}/viewer, where
# `isoquad view` copies them from. Optional and outside `all`: it needs Debian's emscripten
# and tools/node_modules/three (scripts/setup-debian.sh installs both).
set(ISOQUAD_VIEWER_STAGE ${CMAKE_BINARY_DIR}/viewer/stage)
set(ISOQUAD_VIEWER_STAGE ${ISOQUAD_VIEWER_STAGE} PARENT_SCOPE)
set(three ${CMAKE_SOURCE_DIR}/tools/node_modules/three)
find_program(ISOQUAD_EMCMAKE emcmake)
find_program(ISOQUAD_NODE node)
find_path(ISOQUAD_FLATBUFFERS_PARENT flatbuffers/flatbuffers.h)
if(NOT ISOQUAD_EMCMAKE OR NOT ISOQUAD_NODE OR NOT EXISTS ${three}/build/three.module.js OR NOT ISOQUAD_FLATBUFFERS_PARENT)
  message(STATUS "viewer: no `viewer` target (needs emcmake, node, tools/node_modules/three, FlatBuffers headers)")
  set(ISOQUAD_HAVE_VIEWER OFF PARENT_SCOPE)
  return()
endif()
set(ISOQUAD_HAVE_VIEWER ON PARENT_SCOPE)

# Only FlatBuffers' own folder goes on the wasm include path (not /usr/include: glibc's headers
# would shadow emscripten's).
set(fb_include ${CMAKE_CURRENT_BINARY_DIR}/flatbuffers_include)
file(MAKE_DIRECTORY ${fb_include})
file(CREATE_LINK ${ISOQUAD_FLATBUFFERS_PARENT}/flatbuffers ${fb_include}/flatbuffers SYMBOLIC)

set(wasm_dir ${CMAKE_CURRENT_BINARY_DIR}/wasm)
# Debian's emscripten 3.1.6 needs NODE_PATH for its own node tools (acorn) and node as the
# cross-compiling emulator (shared/notes/toolchain.md).
set(em_env ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
set(page_files index.html viewer.js rom_model.js)
set(three_files ${three}/build/three.module.js ${three}/build/three.core.js
  ${three}/examples/jsm/controls/OrbitControls.js ${three}/LICENSE)
list(TRANSFORM page_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/* ${CMAKE_SOURCE_DIR}/bindings_c/isoquad.h)
add_custom_command(
  OUTPUT ${wasm_dir}/isoquad_wasm.js
  COMMAND ${em_env} ${ISOQUAD_EMCMAKE} ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/wasm -B ${wasm_dir}
          -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CROSSCOMPILING_EMULATOR=${ISOQUAD_NODE}
          -DISOQUAD_SOURCE_DIR=${CMAKE_SOURCE_DIR} -DISOQUAD_FORMAT_INCLUDE=${CMAKE_BINARY_DIR}/formats/include
          -DISOQUAD_FLATBUFFERS_INCLUDE=${fb_include} > ${wasm_dir}.configure.log
  COMMAND ${em_env} ${CMAKE_COMMAND} --build ${wasm_dir}
  DEPENDS ${runtime_sources} wasm/CMakeLists.txt wasm/api_glue.c isoquad_format_gen
  COMMENT "emscripten: the runtime as WebAssembly (viewer/wasm)"
  VERBATIM)
add_custom_target(viewer
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ISOQUAD_VIEWER_STAGE}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${page_files} ${three_files} ${wasm_dir}/isoquad_wasm.js
          ${ISOQUAD_VIEWER_STAGE}
  DEPENDS ${wasm_dir}/isoquad_wasm.js ${page_files}
  COMMENT "viewer: page, runtime and three.js in ${ISOQUAD_VIEWER_STAGE}"
  VERBATIM)
