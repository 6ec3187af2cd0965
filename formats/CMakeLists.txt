# morphkit::formats: every file format. libpng and libjpeg-turbo only in the codec files
# (png_decoder, png_encoder, jpeg_decoder), OpenCV (core, imgproc) only in silhouette and pictures,
# nlohmann only in json_* files and the report, tinygltf only in the glTF writer.
# Sources are globbed (CONFIGURE_DEPENDS re-globs on every build), not listed: every unit is one
# file pair named after its function, so a list would only repeat the folder, and several people
# adding units at once would all edit this one list. The fuzz build (tests/fuzz) globs the same files.
file(GLOB MORPHKIT_FORMATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(morphkit_formats STATIC ${MORPHKIT_FORMATS_SOURCES})
add_library(morphkit::formats ALIAS morphkit_formats)
target_include_directories(morphkit_formats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_formats PUBLIC morphkit::core
  PRIVATE nlohmann_json::nlohmann_json morphkit_opencv morphkit_image_codecs TinyGLTF::TinyGLTF)
if(MORPHKIT_PRECOMPILE_HEADERS)
  target_precompile_headers(morphkit_formats PRIVATE <Eigen/Dense> <vector> <string>)
endif()
