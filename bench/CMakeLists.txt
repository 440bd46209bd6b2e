# Google Benchmark programs, one folder per area. Results are recorded in README / docs.
find_package(benchmark REQUIRED)
foreach(area runtime rom quads family surface field param mesh)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
