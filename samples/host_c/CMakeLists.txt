# A plain C program that links only the runtime: what a simulator or game would do.
# Inside the isoquad tree it links the runtime being built. On its own it finds an installed
# isoquad (docs/packaging.md):
#   cmake -S samples/host_c -B b -DCMAKE_PREFIX_PATH=PREFIX              # find_package
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig cmake -S samples/host_c -B b -DHOST_C_PKGCONFIG=ON
# and, with find_package, -DHOST_C_STATIC=ON links the static library instead of the shared one.
# Without CMake: cc main.c $(pkg-config --cflags --libs isoquad)
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(iq_host_c LANGUAGES C)
  option(HOST_C_PKGCONFIG "Find the installed runtime with pkg-config instead of find_package" OFF)
  option(HOST_C_STATIC "Link the static runtime (find_package only)" OFF)
  if(HOST_C_PKGCONFIG)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(ISOQUAD REQUIRED IMPORTED_TARGET isoquad>=1.1)
    set(iq_runtime PkgConfig::ISOQUAD)
  else()
    find_package(isoquad 1.1 CONFIG REQUIRED)
    set(iq_runtime isoquad::runtime$<$<BOOL:${HOST_C_STATIC}>:_static>)
  endif()
else()
  set(iq_runtime isoquad::runtime)
endif()

add_executable(iq_host_c main.c)
target_link_libraries(iq_host_c PRIVATE ${iq_runtime})
set_target_properties(iq_host_c PROPERTIES LINKER_LANGUAGE C C_STANDARD 99 C_EXTENSIONS OFF)
