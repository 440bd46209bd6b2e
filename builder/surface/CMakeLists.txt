# isoquad_surface: points and curves on a triangle mesh, MVC harmonic functions, iso-curves,
# gradient tracing, cutting into patches, square/disk/annulus maps, point location in a
# map's domain, curve intersection. CGAL is used in one TU only (cut_insert.cpp: constrained
# Delaunay re-triangulation of the faces a curve touches).
add_library(isoquad_surface STATIC
  surface_point.cpp
  harmonic.cpp
  iso_curves.cpp
  trace.cpp
  cut_insert.cpp
  cut_patches.cpp
  hole_fill.cpp
  square_map.cpp
  point_location.cpp
  curve_intersection.cpp
  closest_point.cpp)
target_include_directories(isoquad_surface PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_surface PUBLIC Eigen3::Eigen OpenMeshCore PRIVATE CGAL::CGAL)
