# morphkit::core: algorithms only (no I/O). CGAL is confined to cdt_cgal.cpp.
add_library(morphkit_core STATIC
  geometry/polygon.cpp
  geometry/validate_polygon.cpp
  triangulation/cdt_cgal.cpp
  triangulation/check_compatible_mesh.cpp
  triangulation/compatible_triangulation.cpp
  triangulation/convex_pair_triangulation.cpp
  triangulation/link_path.cpp
  triangulation/mean_value_mapping.cpp
  triangulation/optimal_pair_triangulation.cpp
  triangulation/overlay_pair_triangulation.cpp
  triangulation/polygon_visibility.cpp
  triangulation/correspondence.cpp
  triangulation/mesh_quality.cpp
)
add_library(morphkit::core ALIAS morphkit_core)
target_include_directories(morphkit_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphkit_core PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
