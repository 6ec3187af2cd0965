# Image file codecs of formats/ (issue 27: lean libraries instead of OpenCV's imgcodecs):
# libpng (Debian: libpng-dev) reads and writes PNG: silhouettes, textures, frames, contact sheets,
# pictures; libjpeg-turbo (libjpeg62-turbo-dev) reads JPEG textures and silhouettes. GIF, BMP and
# PNM are decoded by morphkit itself.
if(TARGET morphkit_image_codecs)
  return()
endif()
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
add_library(morphkit_image_codecs INTERFACE)
target_link_libraries(morphkit_image_codecs INTERFACE PNG::PNG JPEG::JPEG)
