# CLI tests: CTest runs the real executables (${cli_bin}/<tool>: the built ones, or those of
# MORPHKIT_CLI_BIN_DIR, tests/CMakeLists.txt) through run_tool.cmake and checks the exit code,
# stderr (empty on success, one "<tool>: error: ..." line on failure), and the outputs with
# cli-check (a reader built on formats/ and check_compatible_mesh()).
if(NOT TARGET ct-triangulate)
  return()
endif()
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)  # test names read like sentences: "cli: ct-triangulate: ..."
endif()

add_executable(cli-check cli_check.cpp)
target_link_libraries(cli-check PRIVATE morphkit::formats morphkit::core CLI11::CLI11
                                        nlohmann_json::nlohmann_json)

# cli_test(<tool> <name> [RC n] [ARGS ...] [STDIN f] [STDERR mode] [STDERR_REGEX re] [STDOUT mode]
#          [STDOUT_REGEX re] [OUT_EMPTY] [FILES ...] [REPEAT ...] [CHECK1 ...] ... [CHECK6 ...])
function(cli_test tool name)
  set(one RC STDIN STDERR STDERR_REGEX STDOUT STDOUT_REGEX)
  set(multi ARGS FILES REPEAT CHECK1 CHECK2 CHECK3 CHECK4 CHECK5 CHECK6)
  cmake_parse_arguments(T "OUT_EMPTY" "${one}" "${multi}" ${ARGN})
  set(defs -DTOOL=${cli_bin}/${tool} -DCHECKER=$<TARGET_FILE:cli-check>
           -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work/${tool}/${name}
           -DDATA=${PROJECT_SOURCE_DIR}/testdata)
  if(T_OUT_EMPTY)
    list(APPEND defs -DOUT_EMPTY=ON)
  endif()
  foreach(key ${one})
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  foreach(key ${multi})
    if(DEFINED T_${key})
      string(REPLACE ";" "|" joined "${T_${key}}")
      list(APPEND defs "-D${key}=${joined}")
    endif()
  endforeach()
  add_test(NAME "cli: ${tool}: ${name}"
           COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties("cli: ${tool}: ${name}" PROPERTIES LABELS "cli;${tool}")
endfunction()

# One file of cases per tool, named after it (ct_triangulate.cmake, ct_refine.cmake, ...).
file(GLOB tool_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(REMOVE_ITEM tool_cases ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
foreach(cases ${tool_cases})
  include(${cases})
endforeach()
