# Runs one CLI test case: cmake -D... -P run_tool.cmake (registered by tests/cli/CMakeLists.txt).
#
# Inputs (lists use | between items, since ; would be split by add_test):
#   TOOL        executable under test           WORKDIR   scratch folder, emptied first
#   ARGS        its arguments                   STDIN     file fed to its standard input
#   RC          expected exit code (default 0)
#   STDERR      "empty" (default when RC is 0), "one-error-line" (default otherwise: exactly one
#               line, starting "<tool>: error: ") or "any"
#   STDERR_REGEX  regular expression stderr must match (e.g. the file name)
#   STDOUT      "empty" (default when RC is not 0), "nonempty" or "any"
#   STDOUT_REGEX  regular expression stdout must match
#   FILES       files that must exist afterwards; OUT_EMPTY=ON: the output folder must stay empty
#               (no output, no leftover temporary file)
#   CHECKER, CHECK1..CHECK6  checker command lines run after the tool, each must exit 0
#   REPEAT      files (or @STDOUT@) that must be byte-identical when the tool is run a second time
# In ARGS, STDIN, FILES, CHECKn and REPEAT: @OUT@ is WORKDIR/out (the tool's output folder),
# @DATA@ the testdata folder, @STDOUT@ the captured stdout of the first run.
cmake_minimum_required(VERSION 3.16)

function(fail message)
  message(FATAL_ERROR "${message}\n--- command: ${TOOL} ${ARGS}\n--- rc: ${rc}\n"
                      "--- stdout:\n${out}\n--- stderr:\n${err}")
endfunction()

macro(expand var)
  string(REPLACE "@OUT@" "${WORKDIR}/out" ${var} "${${var}}")
  string(REPLACE "@DATA@" "${DATA}" ${var} "${${var}}")
  string(REPLACE "@STDOUT@" "${WORKDIR}/stdout.txt" ${var} "${${var}}")
  string(REPLACE "|" ";" ${var} "${${var}}")
endmacro()

foreach(var ARGS STDIN FILES REPEAT CHECK1 CHECK2 CHECK3 CHECK4 CHECK5 CHECK6)
  expand(${var})
endforeach()
if(NOT DEFINED RC)
  set(RC 0)
endif()
if(NOT STDERR)
  if(RC EQUAL 0)
    set(STDERR empty)
  else()
    set(STDERR one-error-line)
  endif()
endif()
if(NOT STDOUT)
  if(RC EQUAL 0)
    set(STDOUT any)
  else()
    set(STDOUT empty)
  endif()
endif()

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}/out")

macro(run_once suffix)
  if(STDIN)
    execute_process(COMMAND "${TOOL}" ${ARGS} INPUT_FILE "${STDIN}" RESULT_VARIABLE rc
                    OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY "${WORKDIR}")
  else()
    execute_process(COMMAND "${TOOL}" ${ARGS} RESULT_VARIABLE rc
                    OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY "${WORKDIR}")
  endif()
  file(WRITE "${WORKDIR}/stdout${suffix}.txt" "${out}")
endmacro()

run_once("")
if(NOT "${rc}" STREQUAL "${RC}")
  fail("expected exit code ${RC}")
endif()

get_filename_component(tool_name "${TOOL}" NAME_WE)
if(STDERR STREQUAL "empty" AND NOT err STREQUAL "")
  fail("expected an empty stderr")
elseif(STDERR STREQUAL "one-error-line")
  if(NOT err MATCHES "^${tool_name}: error: [^\n]+\n$")
    fail("expected exactly one line on stderr, starting '${tool_name}: error: '")
  endif()
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  fail("stderr does not match '${STDERR_REGEX}'")
endif()
if(STDOUT STREQUAL "empty" AND NOT out STREQUAL "")
  fail("expected an empty stdout")
elseif(STDOUT STREQUAL "nonempty" AND out STREQUAL "")
  fail("expected output on stdout")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  fail("stdout does not match '${STDOUT_REGEX}'")
endif()

if(OUT_EMPTY)
  file(GLOB_RECURSE left LIST_DIRECTORIES true "${WORKDIR}/out/*")
  file(GLOB_RECURSE hidden LIST_DIRECTORIES true "${WORKDIR}/out/.*")
  if(left OR hidden)
    fail("expected no file in the output folder, found: ${left} ${hidden}")
  endif()
endif()
foreach(f ${FILES})
  if(NOT EXISTS "${f}")
    fail("expected output file ${f}")
  endif()
endforeach()

foreach(n 1 2 3 4 5 6)
  if(CHECK${n})
    execute_process(COMMAND "${CHECKER}" ${CHECK${n}} RESULT_VARIABLE check_rc
                    OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
    if(NOT check_rc EQUAL 0)
      fail("check failed: cli-check ${CHECK${n}}\n${check_out}${check_err}")
    endif()
  endif()
endforeach()

if(REPEAT)
  set(i 0)
  foreach(f ${REPEAT})
    file(READ "${f}" first_${i} HEX)
    math(EXPR i "${i} + 1")
  endforeach()
  run_once("2")
  if(NOT "${rc}" STREQUAL "${RC}")
    fail("second run: expected exit code ${RC}")
  endif()
  set(i 0)
  foreach(f ${REPEAT})
    if(f STREQUAL "${WORKDIR}/stdout.txt")
      file(READ "${WORKDIR}/stdout2.txt" again HEX)
    else()
      file(READ "${f}" again HEX)
    endif()
    if(NOT first_${i} STREQUAL again)
      fail("second run wrote different bytes to ${f}")
    endif()
    math(EXPR i "${i} + 1")
  endforeach()
endif()
