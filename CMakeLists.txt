cmake_minimum_required(VERSION 3.20)
# The version is also in bindings_c/isoquad.h (IQ_VERSION_*); bindings_c/ checks they agree.
project(isoquad VERSION 1.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

# Release unless told otherwise: CGAL assertions at -O0 make the geometry 20-30x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ISOQUAD_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The runtime alone (libisoquad_runtime.so/.a, isoquad.h and the C host sample): needs only a
# C/C++ compiler and FlatBuffers (flatc and headers, for the generated reader compiled into it).
option(ISOQUAD_RUNTIME_ONLY "Build only the runtime: no builder, CLI, tests or benchmarks" OFF)
if(ISOQUAD_RUNTIME_ONLY)
  # Normal variables take precedence over the option() calls below (policy CMP0077).
  set(ISOQUAD_BUILD_BUILDER OFF)
  set(ISOQUAD_BUILD_TESTS OFF)
  set(ISOQUAD_BUILD_BENCH OFF)
endif()
option(ISOQUAD_BUILD_BUILDER "Build the builder (needs Eigen, OpenMesh, CGAL, tinygltf)" ON)
option(ISOQUAD_BUILD_TESTS "Build the tests" ON)
option(ISOQUAD_BUILD_BENCH "Build the benchmarks" ON)
option(ISOQUAD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(
  "$<$<COMPILE_LANGUAGE:C,CXX>:-Wall;-Wextra>"
)
if(ISOQUAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(ISOQUAD_VERSION_STRING "${PROJECT_VERSION}")

# The ROM file contract: formats/ generates the FlatBuffers header both sides use.
add_subdirectory(formats)
add_subdirectory(runtime)
add_subdirectory(bindings_c)
add_subdirectory(viewer)  # before builder: the CLI's `view` command reads ISOQUAD_VIEWER_STAGE
if(ISOQUAD_BUILD_BUILDER)
  add_subdirectory(builder)
endif()
add_subdirectory(samples)
if(ISOQUAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISOQUAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ISOQUAD_FUZZ)
  add_subdirectory(fuzz)
endif()

# cmake --install: runtime, header, CLI, CMake package and pkg-config file (docs/packaging.md).
include(cmake/install.cmake)
