# cmake -DHOST_SRC=samples/host_c -DWORK=dir -DPREFIX=dir -DHOW=find_package|pkg-config|cc
#       [-DSTATIC=ON] -DROM=file.iqrom -DPARAMETER=name -DGENERATOR=name -DCC=compiler
#       -P host_c.cmake
# Builds samples/host_c outside the tree against the installed PREFIX only (no source tree
# include path, no FlatBuffers), runs it on ROM and checks how it was linked. HOW: its
# CMakeLists.txt with find_package (STATIC: isoquad::runtime_static) or with pkg-config, or
# (cc) one compiler line with `pkg-config --cflags --libs isoquad`, as a Makefile would.
file(REMOVE_RECURSE "${WORK}")
set(options -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${CC})
if(HOW STREQUAL "pkg-config" OR HOW STREQUAL "cc")
  list(APPEND options -DHOST_C_PKGCONFIG=ON)
  set(ENV{PKG_CONFIG_PATH} "${PREFIX}/lib/pkgconfig")
  execute_process(COMMAND pkg-config --modversion isoquad OUTPUT_VARIABLE v OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND pkg-config --cflags isoquad OUTPUT_VARIABLE cflags OUTPUT_STRIP_TRAILING_WHITESPACE)
  message(STATUS "pkg-config: isoquad ${v}, cflags ${cflags}")
  if(NOT cflags MATCHES "^-I.*/include$")
    message(FATAL_ERROR "pkg-config --cflags isoquad: '${cflags}', expected -I<prefix>/include")
  endif()
else()
  list(APPEND options -DCMAKE_PREFIX_PATH=${PREFIX})
endif()
if(STATIC)
  list(APPEND options -DHOST_C_STATIC=ON)
endif()
if(HOW STREQUAL "cc")
  # The loader finds the runtime through LD_LIBRARY_PATH here: pkg-config gives no rpath.
  file(MAKE_DIRECTORY "${WORK}")
  execute_process(COMMAND pkg-config --libs isoquad OUTPUT_VARIABLE libs OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(flags UNIX_COMMAND "${cflags} ${libs}")
  set(out "${CC} -std=c99 ${HOST_SRC}/main.c ${flags}")
  execute_process(COMMAND ${CC} -std=c99 -Wall -Werror "${HOST_SRC}/main.c" ${flags} -o "${WORK}/iq_host_c"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE cc_out ERROR_VARIABLE cc_out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${out} failed:\n${cc_out}")
  endif()
  set(ENV{LD_LIBRARY_PATH} "${PREFIX}/lib")
else()
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${HOST_SRC}" -B "${WORK}" -G "${GENERATOR}" ${options}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${HOST_SRC} (${HOW}) failed:\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}" --verbose RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${HOST_SRC} (${HOW}) failed:\n${out}")
  endif()
endif()
if(out MATCHES "-I[^ ]*(bindings_c|formats|flatbuffers)")
  message(FATAL_ERROR "the host was compiled with an include path outside the prefix:\n${out}")
endif()

execute_process(COMMAND "${WORK}/iq_host_c" "${ROM}" "${PARAMETER}" "${WORK}/out" 3
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "parameter 0: " OR NOT out MATCHES "wrote .*out_morph.glb"
   OR out MATCHES "version mismatch")
  message(FATAL_ERROR "iq_host_c exit ${rc}")
endif()

execute_process(COMMAND readelf -d "${WORK}/iq_host_c" OUTPUT_VARIABLE dyn)
if(STATIC)
  if(dyn MATCHES "libisoquad_runtime")
    message(FATAL_ERROR "the static host still needs the shared runtime:\n${dyn}")
  endif()
else()
  execute_process(COMMAND ldd "${WORK}/iq_host_c" OUTPUT_VARIABLE deps)
  if(NOT deps MATCHES "libisoquad_runtime\\.so\\.[0-9]+ => ${PREFIX}/lib/")
    message(FATAL_ERROR "the host does not load the installed runtime by its SONAME:\n${deps}")
  endif()
endif()
