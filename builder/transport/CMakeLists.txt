# isoquad_transport: the reference's layout carried onto an instance by region-wise disk maps
# (design brief, decision 8). Downstream of decompose (layout curves, loops, regions),
# upstream of param (which embeds the curves it returns).
add_library(isoquad_transport STATIC region_set.cpp region_chart.cpp loop_map.cpp map_energy.cpp chart_relax.cpp ring_twist.cpp geodesic_path.cpp transport.cpp transport_json.cpp arc_fairing.cpp)
target_include_directories(isoquad_transport PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_transport PUBLIC isoquad_decompose isoquad_surface isoquad_mesh)
# geodesic_path.cpp is the one CGAL translation unit (exact geodesics for the cut paths).
target_link_libraries(isoquad_transport PRIVATE CGAL::CGAL)
