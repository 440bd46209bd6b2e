# A plain C program that links only the runtime: what a simulator or game would do.
add_executable(iq_host_c main.c)
target_link_libraries(iq_host_c PRIVATE isoquad_runtime)
set_target_properties(iq_host_c PROPERTIES LINKER_LANGUAGE C C_STANDARD 99 C_EXTENSIONS OFF)
