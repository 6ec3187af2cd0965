# tools_common and one executable per tools/<tool>/main.cpp (kebab-case names), all in <build>/bin.
add_subdirectory(common)

# morphkit_add_tool(<name>): tools/<name>/main.cpp linked with morphkit_tools_common and with the
# tool's other .cpp files (its argument parsing and helpers), installed into <prefix>/bin and
# listed in the global property MORPHKIT_TOOLS (for the install tests). The other .cpp files form
# the static library morphkit_tool_<name>, listed in MORPHKIT_TOOL_LIBRARIES, which the tool tests
# link to parse argument lists without running the tool.
function(morphkit_add_tool name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  if(sources)
    string(REPLACE "-" "_" library morphkit_tool_${name})
    add_library(${library} STATIC ${sources})
    target_link_libraries(${library} PUBLIC morphkit_tools_common)
    target_link_libraries(${name} PRIVATE ${library})
    set_property(GLOBAL APPEND PROPERTY MORPHKIT_TOOL_LIBRARIES ${library})
  endif()
  target_link_libraries(${name} PRIVATE morphkit_tools_common)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY MORPHKIT_TOOLS ${name})
endfunction()

# Tools are found by folder (each tools/<name>/main.cpp), for the reason given in core/CMakeLists.txt.
file(GLOB tool_mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(main ${tool_mains})
  get_filename_component(dir ${main} DIRECTORY)
  get_filename_component(tool ${dir} NAME)
  morphkit_add_tool(${tool})
endforeach()
