# isoquad_report: the build report (isoquad report, isoquad build --report): an HTML page with
# pictures drawn by its own small rasteriser and charts, written as PNG by stb_image_write
# (Debian libstb-dev). The last library of the chain: it reads the quads folder, the family's
# layout and the ROM; nothing upstream links it.
add_library(isoquad_report STATIC image.cpp raster.cpp colour_map.cpp text.cpp chart.cpp mesh_view.cpp
  report_data.cpp report_page.cpp)
target_include_directories(isoquad_report PUBLIC ${CMAKE_SOURCE_DIR}/builder)
target_link_libraries(isoquad_report PUBLIC isoquad_family isoquad_rom isoquad_quads isoquad_layout isoquad_util
                      Eigen3::Eigen nlohmann_json::nlohmann_json)
