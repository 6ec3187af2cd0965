# libFuzzer targets, one per reader plus the triangulation (built only with -DMORPHKIT_FUZZ=ON and
# clang, see cmake/fuzz.cmake; scripts/fuzz.sh builds and runs them). Seeds: testdata/fuzz/<name>/.
#
# The targets link their own copy of core/ and formats/ without core/refinement/ and core/render/,
# which no reader and not the triangulation use: it keeps the instrumented build smaller.
file(GLOB_RECURSE fuzz_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
list(FILTER fuzz_core_sources EXCLUDE REGEX "/core/(refinement|render)/")
file(GLOB fuzz_formats_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/formats/*.cpp)
add_library(morphkit_fuzz_libs STATIC ${fuzz_core_sources} ${fuzz_formats_sources})
target_include_directories(morphkit_fuzz_libs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_fuzz_libs PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL LBFGSpp::LBFGSpp nlohmann_json::nlohmann_json morphkit_opencv
          morphkit_image_codecs           TinyGLTF::TinyGLTF)

set(MORPHKIT_FUZZ_TARGETS
  fuzz_polygon_json fuzz_compatible_mesh_json fuzz_morph_frames_json fuzz_skeleton_csv fuzz_bvh
  fuzz_gp_model_json fuzz_gp_model_binary fuzz_silhouette fuzz_triangulation
  fuzz_calibration_skeleton_json fuzz_asf_amc fuzz_v3d fuzz_kinect_recording
  fuzz_kinect_joint_map_json)
foreach(name ${MORPHKIT_FUZZ_TARGETS})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE morphkit_fuzz_libs)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${MORPHKIT_FUZZ_TARGETS})
