# morphkit::core: algorithms only (no I/O). CGAL is confined to triangulation/cdt_cgal.cpp:
# it is the only file that includes a CGAL header (the link below is PRIVATE). LBFGSpp (header-only)
# serves the GP hyper-parameter fit in posture/.
# Sources are globbed (CONFIGURE_DEPENDS re-globs on every build), not listed: every unit is one
# file pair named after its function, so a list would only repeat the folder, and several people
# adding units at once would all edit this one list. The fuzz build (tests/fuzz) globs the same files.
file(GLOB_RECURSE MORPHKIT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(morphkit_core STATIC ${MORPHKIT_CORE_SOURCES})
add_library(morphkit::core ALIAS morphkit_core)
target_include_directories(morphkit_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL LBFGSpp::LBFGSpp)
if(MORPHKIT_PRECOMPILE_HEADERS)
  target_precompile_headers(morphkit_core PRIVATE <Eigen/Dense> <vector> <string>)
endif()
