# The isoquad runtime compiled to WebAssembly for the viewer page (configured by emcmake from
# viewer/CMakeLists.txt's `viewer` target; not part of the main build). The runtime sources are
# compiled unchanged; api_glue.c adds scalar accessors so the page needs no struct layouts.
cmake_minimum_required(VERSION 3.20)
project(isoquad_wasm C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_C_STANDARD 99)
if(NOT ISOQUAD_SOURCE_DIR OR NOT ISOQUAD_FORMAT_INCLUDE OR NOT ISOQUAD_FLATBUFFERS_INCLUDE)
  message(FATAL_ERROR "configure through the main build's `viewer` target (needs ISOQUAD_SOURCE_DIR, "
                      "ISOQUAD_FORMAT_INCLUDE, ISOQUAD_FLATBUFFERS_INCLUDE)")
endif()

# Every file in runtime/ is the runtime: no list to keep in step with runtime/CMakeLists.txt.
file(GLOB runtime_sources CONFIGURE_DEPENDS ${ISOQUAD_SOURCE_DIR}/runtime/*.cpp ${ISOQUAD_SOURCE_DIR}/runtime/*.c)

add_executable(isoquad_wasm ${runtime_sources} api_glue.c)
target_include_directories(isoquad_wasm PRIVATE ${ISOQUAD_SOURCE_DIR}/bindings_c ${ISOQUAD_SOURCE_DIR}/runtime
  ${ISOQUAD_FORMAT_INCLUDE})
# Only FlatBuffers' own folder: a system include dir would put glibc's headers before emscripten's.
target_include_directories(isoquad_wasm SYSTEM PRIVATE ${ISOQUAD_FLATBUFFERS_INCLUDE})
# SIMD: the mode accumulation loop is auto-vectorised into WebAssembly SIMD (128-bit; every
# current browser runs it); docs/viewer.md has the time per frame with and without.
option(ISOQUAD_WASM_SIMD "WebAssembly SIMD (-msimd128)" ON)
target_compile_options(isoquad_wasm PRIVATE -O3 $<$<BOOL:${ISOQUAD_WASM_SIMD}>:-msimd128>
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
set(exports _malloc _free _iq_close _iq_parameter_count _iq_vertex_count _iq_quad_count _iq_triangle_count
  _iq_mode_count _iq_get_quads _iq_get_triangles _iq_eval _iq_eval_vertex_uncertainty _iq_has_variance
  _iq_length_unit _iq_status_message _iq_default_parameters
  _iqw_open _iqw_error _iqw_parameter_name _iqw_parameter_unit _iqw_parameter_min _iqw_parameter_max
  _iqw_parameter_default _iqw_parameter_period _iqw_uncertainty_rms)
string(REPLACE ";" "," exports "${exports}")
# SINGLE_FILE: the wasm is embedded (base64) in the .js, so the same file serves a static server
# and a page opened from disk (file:// cannot fetch a .wasm); MODULARIZE: a factory, no globals
# but createIsoquad.
target_link_options(isoquad_wasm PRIVATE -O3 -sMODULARIZE=1 -sEXPORT_NAME=createIsoquad -sSINGLE_FILE=1
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node -sEXPORTED_FUNCTIONS=${exports}
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString,HEAPU8,HEAPU32,HEAPF32,HEAPF64)
