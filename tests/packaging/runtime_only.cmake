# cmake -DSOURCE=dir -DWORK=dir -DGENERATOR=name [-DLAUNCHER=ccache] -P runtime_only.cmake
# Configures and builds the tree with -DISOQUAD_RUNTIME_ONLY=ON in WORK and fails if any
# builder dependency was looked up: the runtime alone needs a compiler and FlatBuffers.
file(REMOVE_RECURSE "${WORK}")
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}" -G "${GENERATOR}"
                        -DCMAKE_BUILD_TYPE=Release -DISOQUAD_RUNTIME_ONLY=ON ${launcher}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure with -DISOQUAD_RUNTIME_ONLY=ON failed:\n${out}")
endif()
file(STRINGS "${WORK}/CMakeCache.txt" found REGEX "^(Eigen3|OpenMesh|CGAL|TinyGLTF|nlohmann_json|GTest|benchmark)_DIR:")
if(found)
  message(FATAL_ERROR "the runtime-only build looked up builder dependencies: ${found}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the runtime-only build failed:\n${out}")
endif()
if(EXISTS "${WORK}/builder")
  message(FATAL_ERROR "the runtime-only build configured the builder")
endif()
message(STATUS "runtime-only build in ${WORK}")
