# The offline builder. Data flows one way, and so do the library dependencies:
#   mesh -> surface -> decompose -> layout -> transport -> param -> quads -> rom -> family -> report -> cli
# Each folder is one static library; a module links only modules upstream of it.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG)
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(util)
add_subdirectory(mesh)
add_subdirectory(design)
add_subdirectory(surface)
add_subdirectory(decompose)
add_subdirectory(layout)
add_subdirectory(transport)
add_subdirectory(param)
add_subdirectory(quads)
add_subdirectory(rom)
add_subdirectory(family)
add_subdirectory(report)
add_subdirectory(cli)
