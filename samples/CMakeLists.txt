# Sample families (python/gmsh scripts, run by the family tests) and the C host program.
add_subdirectory(host_c)
