# morphkit: planar shape morphing and Kinect posture correction toolchain.
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(morphkit VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MORPHKIT_TOP_LEVEL ON)
else()
  set(MORPHKIT_TOP_LEVEL OFF)
endif()

option(MORPHKIT_BUILD_TESTS "Build the test suite" ${MORPHKIT_TOP_LEVEL})
option(MORPHKIT_BUILD_BENCH "Build the benchmarks" ${MORPHKIT_TOP_LEVEL})
option(MORPHKIT_WERROR "Treat warnings as errors" OFF)
# Precompiled Eigen (and Catch2 in the tests): the two headers are most of the compile time of a
# unit (most of it in a test file), and CI builds everything twice. OFF to check that every file
# includes what it uses.
option(MORPHKIT_PRECOMPILE_HEADERS "Precompile Eigen and Catch2" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)

add_compile_options(-Wall -Wextra)
# Each executable records only the shared libraries it calls into (issue 27: start-up time), not
# every library a static archive or an interface target names.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_link_options(-Wl,--as-needed)
endif()
if(MORPHKIT_WERROR)
  add_compile_options(-Werror)
endif()
include(cmake/sanitize.cmake)
include(cmake/fuzz.cmake)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake/deps)
include(eigen)
include(cgal)
include(opencv)
include(image_codecs)
include(nlohmann_json)
include(cli11)
include(tinygltf)
include(lbfgspp)

add_subdirectory(core)
add_subdirectory(formats)
add_subdirectory(tools)
include(cmake/install.cmake)
include(cmake/packaging.cmake)

if(MORPHKIT_BUILD_TESTS)
  enable_testing()
  include(catch2)
  add_subdirectory(tests)
endif()
if(MORPHKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MORPHKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
