# morphkit_tools_common: the shared catch ladder, exit codes, logging and TTY-only progress.
add_library(morphkit_tools_common STATIC
  add_texture_options.cpp
  input_file.cpp
  load_texture.cpp
  log.cpp
  mesh_quality_report.cpp
  output_file.cpp
  parse_size.cpp
  progress_bar.cpp
  require_one_dash.cpp
  require_valid_mesh.cpp
  run_tool.cpp
  verbosity_flag.cpp
  warn_degenerate_triangles.cpp
)
add_library(morphkit::tools_common ALIAS morphkit_tools_common)
target_include_directories(morphkit_tools_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(morphkit_tools_common PRIVATE MORPHKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(morphkit_tools_common PUBLIC CLI11::CLI11 morphkit::formats morphkit::core)
