# morphkit::formats: every file format. OpenCV only in image files (silhouette, mesh_picture),
# nlohmann only in json_* files and the report, tinygltf only in the glTF writer.
file(GLOB MORPHKIT_FORMATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(morphkit_formats STATIC ${MORPHKIT_FORMATS_SOURCES})
add_library(morphkit::formats ALIAS morphkit_formats)
target_include_directories(morphkit_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_formats PUBLIC morphkit::core
  PRIVATE nlohmann_json::nlohmann_json morphkit_opencv TinyGLTF::TinyGLTF)
