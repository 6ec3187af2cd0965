# OpenCV is used only in formats/, and only its core and imgproc modules (silhouette contours and
# polygon simplification, drawing the pictures, the contact sheet captions). Not imgcodecs: on
# Debian it links GDAL and with it some 120 more shared libraries (issue 27); image files go
# through libpng and libjpeg-turbo (cmake/deps/image_codecs.cmake).
# Debian's module packages (libopencv-core-dev, -imgproc-dev) ship no OpenCVConfig.cmake, so fall
# back to locating the headers and libraries directly.
if(TARGET morphkit_opencv)
  return()
endif()
add_library(morphkit_opencv INTERFACE)
find_package(OpenCV QUIET COMPONENTS core imgproc)
if(OpenCV_FOUND)
  target_link_libraries(morphkit_opencv INTERFACE ${OpenCV_LIBS})
  target_include_directories(morphkit_opencv INTERFACE ${OpenCV_INCLUDE_DIRS})
else()
  find_path(MORPHKIT_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  foreach(module core imgproc)
    find_library(MORPHKIT_OPENCV_${module} opencv_${module} REQUIRED)
    target_link_libraries(morphkit_opencv INTERFACE ${MORPHKIT_OPENCV_${module}})
  endforeach()
  target_include_directories(morphkit_opencv SYSTEM INTERFACE ${MORPHKIT_OPENCV_INCLUDE})
endif()
