# morphkit::formats: every file format. OpenCV only in image files, nlohmann only in json_* files.
add_library(morphkit_formats STATIC
  output_file.cpp
)
add_library(morphkit::formats ALIAS morphkit_formats)
target_include_directories(morphkit_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_formats PUBLIC morphkit::core PRIVATE nlohmann_json::nlohmann_json morphkit_opencv)
