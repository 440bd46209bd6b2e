# isoquad_cad: STEP/IGES/BREP input through OpenCASCADE. OpenCASCADE is linked PRIVATE and
# its headers are included only here: read_cad.h is plain C++, so the rest of the builder
# (and the runtime) never sees them. CGAL (the remeshing) lives in remesh_faces.cpp only: its
# Handle class and OpenCASCADE's Handle() macro cannot meet in one translation unit.
find_package(OpenCASCADE CONFIG REQUIRED)
add_library(isoquad_cad STATIC read_cad.cpp load_shape.cpp pick_surface.cpp classify_edges.cpp weld_triangulation.cpp face_mesh.cpp
  face_sizes.cpp project_to_brep.cpp remesh_faces.cpp)
target_include_directories(isoquad_cad PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_include_directories(isoquad_cad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(isoquad_cad PUBLIC isoquad_util
  PRIVATE CGAL::CGAL TKSTEP TKIGES TKXSBase TKShHealing TKMesh TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel)
