# morphkit::formats: every file format. OpenCV only in image files (silhouette, mesh_picture),
# nlohmann only in json_* files and the report.
add_library(morphkit_formats STATIC
  format_number.cpp
  gif_decoder.cpp
  json_anchors.cpp
  json_checker.cpp
  json_compatible_mesh.cpp
  json_polygon.cpp
  mesh_picture.cpp
  obj.cpp
  output_file.cpp
  read_polygon.cpp
  report.cpp
  silhouette.cpp
)
add_library(morphkit::formats ALIAS morphkit_formats)
target_include_directories(morphkit_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_formats PUBLIC morphkit::core PRIVATE nlohmann_json::nlohmann_json morphkit_opencv)
