# One Catch2 executable per layer; every TEST_CASE is registered with CTest.
# Test sources are globbed per folder so that adding a test file needs no edit here.
add_library(morphkit_test_main OBJECT main.cpp)
target_link_libraries(morphkit_test_main PUBLIC Catch2::Catch2)

add_library(morphkit_testdata INTERFACE)
target_compile_definitions(morphkit_testdata INTERFACE
  MORPHKIT_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/testdata"
  MORPHKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

function(morphkit_test_executable name)
  cmake_parse_arguments(ARG "" "" "DIRS;LIBS" ${ARGN})
  set(sources)
  foreach(dir ${ARG_DIRS})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_polygons.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE morphkit_test_main morphkit_testdata ${ARG_LIBS})
  if(MORPHKIT_PRECOMPILE_HEADERS)
    target_precompile_headers(${name} PRIVATE <catch2/catch.hpp> <Eigen/Dense> <vector> <string>)
  endif()
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "MORPHKIT_BUILD_DIR=${PROJECT_BINARY_DIR}")
endfunction()

morphkit_test_executable(core_tests DIRS core LIBS morphkit::core)
# The image decoder tests write their PNG and JPEG files with libpng and libjpeg-turbo; the
# encode_bgr_png() tests hand it OpenCV matrices; the textured glTF is read back with tinygltf.
morphkit_test_executable(formats_tests DIRS formats LIBS morphkit::formats morphkit::core
  morphkit_image_codecs morphkit_opencv TinyGLTF::TinyGLTF)
# The tool tests parse argument lists with each tool's own code (tools/<tool>/*.cpp, main.cpp aside).
get_property(tool_libraries GLOBAL PROPERTY MORPHKIT_TOOL_LIBRARIES)
morphkit_test_executable(tools_tests DIRS tools LIBS ${tool_libraries} morphkit_tools_common
  morphkit::formats morphkit::core)

# The tools the CLI and workflow tests run (as ${cli_bin}/<tool>): the built ones in <build>/bin,
# or with -DMORPHKIT_CLI_BIN_DIR=P/bin those of an installed prefix (docs/install.md), so that the
# same cases show that an installed copy behaves exactly like the build.
set(MORPHKIT_CLI_BIN_DIR "" CACHE PATH
    "Run the CLI and workflow tests on the tools in this folder (an installed prefix's bin)")
if(MORPHKIT_CLI_BIN_DIR)
  get_filename_component(cli_bin "${MORPHKIT_CLI_BIN_DIR}" ABSOLUTE)
  message(STATUS "CLI and workflow tests run the tools in ${cli_bin}")
else()
  set(cli_bin ${PROJECT_BINARY_DIR}/bin)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(workflow)
add_subdirectory(install)
