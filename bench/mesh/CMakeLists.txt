# Triangle shape statistics of mesh and CAD files (docs/step.md: the CAD route's triangulation).
add_executable(triangle_quality triangle_quality.cpp)
target_link_libraries(triangle_quality PRIVATE isoquad_mesh)
