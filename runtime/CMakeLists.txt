# isoquad_runtime: the dependency-free evaluator behind bindings_c/isoquad.h.
# C++ without exceptions, RTTI, thread-safe statics or the C++ library, linked as C: the
# shared library needs only libc and libm (tests/runtime checks `ldd`).
set(ISOQUAD_RUNTIME_SOURCES
  allocator.cpp error.cpp open.cpp checksum.cpp check_model.cpp interpolate.cpp geometry.cpp api.cpp
  explain.cpp text.cpp coefficient_range.cpp gltf_frame.cpp glb_export.cpp obj_export.cpp file_export.cpp status.c)

add_library(isoquad_runtime_objects OBJECT ${ISOQUAD_RUNTIME_SOURCES})
target_link_libraries(isoquad_runtime_objects PUBLIC isoquad_c_api isoquad_format)
target_compile_options(isoquad_runtime_objects PRIVATE -fvisibility=hidden
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics -fvisibility-inlines-hidden>)

add_library(isoquad_runtime SHARED $<TARGET_OBJECTS:isoquad_runtime_objects>)
add_library(isoquad_runtime_static STATIC $<TARGET_OBJECTS:isoquad_runtime_objects>)
# One file name for both (libisoquad_runtime.so and .a), so `-lisoquad_runtime` with -static
# takes the archive; installed as the targets isoquad::runtime and isoquad::runtime_static.
foreach(t isoquad_runtime isoquad_runtime_static)
  target_link_libraries(${t} PUBLIC isoquad_c_api m)
  set_target_properties(${t} PROPERTIES LINKER_LANGUAGE C OUTPUT_NAME isoquad_runtime)
endforeach()
set_target_properties(isoquad_runtime PROPERTIES EXPORT_NAME runtime
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
set_target_properties(isoquad_runtime_static PROPERTIES EXPORT_NAME runtime_static)
# The installed names, for code that builds both in this tree and against an install.
add_library(isoquad::runtime ALIAS isoquad_runtime)
add_library(isoquad::runtime_static ALIAS isoquad_runtime_static)
if(NOT ISOQUAD_SANITIZE)
  # Any stray libstdc++ dependency becomes a link error instead of a surprise in `ldd`.
  target_link_options(isoquad_runtime PRIVATE -Wl,--no-undefined)
endif()
