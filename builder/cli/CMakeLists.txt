# The isoquad executable: thin subcommands over the builder libraries and the runtime.
add_executable(isoquad
  main.cpp args.cpp cad_options.cpp
  cmd_inspect.cpp cmd_design.cpp cmd_layout.cpp cmd_mesh.cpp
  cmd_rom.cpp cmd_build.cpp cmd_plan.cpp cmd_info.cpp cmd_eval.cpp cmd_report.cpp cmd_view.cpp viewer_page.cpp)
target_include_directories(isoquad PRIVATE ${CMAKE_SOURCE_DIR}/builder)
target_compile_definitions(isoquad PRIVATE ISOQUAD_VERSION_STRING="${ISOQUAD_VERSION_STRING}"
  ISOQUAD_VIEWER_STAGE="${ISOQUAD_VIEWER_STAGE}")
target_link_libraries(isoquad PRIVATE isoquad_util Threads::Threads)
# Every builder module and the runtime, when present (modules appear as their issues land).
foreach(lib isoquad_mesh isoquad_design isoquad_surface isoquad_decompose isoquad_layout
            isoquad_param isoquad_quads isoquad_rom isoquad_family isoquad_report isoquad_runtime_static)
  if(TARGET ${lib})
    target_link_libraries(isoquad PRIVATE ${lib})
  endif()
endforeach()
