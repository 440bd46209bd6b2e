# isoquad_quads: the quad mesh type, its file I/O, extraction from a layout, quality measures.
# Sources are globbed: several parts of this folder are written side by side.
# surface_distance.cpp is the only CGAL translation unit here.
file(GLOB ISOQUAD_QUADS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(ISOQUAD_QUADS_SOURCES)
  add_library(isoquad_quads STATIC ${ISOQUAD_QUADS_SOURCES})
else()
  add_library(isoquad_quads INTERFACE)
endif()
get_target_property(_type isoquad_quads TYPE)
if(_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(isoquad_quads INTERFACE ${CMAKE_SOURCE_DIR}/builder)
else()
  target_include_directories(isoquad_quads PUBLIC ${CMAKE_SOURCE_DIR}/builder)
  target_link_libraries(isoquad_quads PUBLIC Eigen3::Eigen OpenMeshCore isoquad_util
                        PRIVATE CGAL::CGAL)
  if(TARGET isoquad_mesh)
    target_link_libraries(isoquad_quads PUBLIC isoquad_mesh)
  endif()
  if(TARGET isoquad_layout)
    target_link_libraries(isoquad_quads PUBLIC isoquad_layout)
  endif()
endif()
