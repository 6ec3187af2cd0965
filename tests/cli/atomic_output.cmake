# No-data-loss tests (issue 10): every tool writes each output to a hidden temporary file beside
# the target and renames it when complete, so a run that fails or is killed while writing leaves
# an existing target byte-identical. Included by tests/cli/CMakeLists.txt, this file registers one
# "fail" and one "kill" test per tool; run with cmake -P it executes one such test.
#
# The run is stopped deterministically in the middle of writing by a file-size limit
# (bash `ulimit -f 2`: regular files may not grow past 2048 bytes; pipes are not affected):
#   fail: SIGXFSZ ignored, so the write fails with EFBIG: exit code 4, one error line, the
#         temporary file removed, the old target byte-identical, nothing else in the folder.
#   kill: SIGXFSZ kills the process mid-write: the old target byte-identical; the only thing
#         allowed beside it is the half-written hidden temporary file .<name>.tmp.<pid>[.<n>]
#         (a killed process cannot clean up; it is never renamed onto the target).
# Each test first runs the tool without the limit and checks its output is larger than the limit,
# so the limited run really is interrupted while writing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  find_program(MORPHKIT_BASH bash)
  if(NOT MORPHKIT_BASH)
    return()
  endif()
  # atomic_test(<tool> <target file name in the output folder> ARGS...)
  function(atomic_test tool target)
    if(NOT TARGET ${tool})
      return()
    endif()
    string(REPLACE ";" "|" joined "${ARGN}")
    foreach(mode fail kill)
      set(name "cli: ${tool}: no data loss: ${mode} while writing keeps the old ${target}")
      add_test(NAME "${name}"
               COMMAND ${CMAKE_COMMAND} -DTOOL=${cli_bin}/${tool} -DMODE=${mode}
                       -DBASH=${MORPHKIT_BASH} -DTARGET_FILE=${target} "-DARGS=${joined}"
                       -DDATA=${PROJECT_SOURCE_DIR}/testdata
                       -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work/atomic/${tool}-${mode}
                       -P ${CMAKE_CURRENT_LIST_FILE})
      set_tests_properties("${name}" PROPERTIES LABELS "cli;${tool};atomic")
    endforeach()
  endfunction()

  set(D @DATA@)
  atomic_test(ct-triangulate mesh.json ${D}/silhouettes/human.png ${D}/silhouettes/airplane.png
              --vertices 64 -o @OUT@/mesh.json)
  # A 10-degree target: 0.1 s instead of 9 s for the 20 degrees of the default, and the output
  # is still more than twice the limit.
  atomic_test(ct-refine refined.json ${D}/arap-interp/human_airplane.json --subdivisions 0
              --min-angle 10 -o @OUT@/refined.json)
  atomic_test(ct-eval eval.json ${D}/arap-interp/human_airplane.json --per-triangle
              -o @OUT@/eval.json)
  atomic_test(arap-interp frames.json ${D}/arap-interp/human_airplane.json --frames 10
              -o @OUT@/frames.json)
  atomic_test(posture-sim mocap.csv --seconds 2 -k /dev/null -m @OUT@/mocap.csv)
  atomic_test(skeleton-convert kinect.csv ${D}/skeleton-convert/azure.csv --from azure
              -o @OUT@/kinect.csv)
  atomic_test(posture-train model.json --pair ${D}/posture/walk_kinect.csv
              ${D}/posture/walk_mocap.csv --regions 4 --samples 10 -o @OUT@/model.json)
  atomic_test(morph-render sheet.png ${D}/morph-render/human_airplane_frames.json
              --sheet @OUT@/sheet.png)
  atomic_test(posture-eval error.png ${D}/posture/walk_kinect.csv ${D}/posture/walk_mocap.csv
              --plot @OUT@/error.png)
  atomic_test(pose-deform posed.json ${D}/pose-deform/mesh.json
              --skeleton ${D}/pose-deform/calibration.json --posture ${D}/pose-deform/reach.csv
              --frame 60 -o @OUT@/posed.json)
  if(EXISTS ${PROJECT_SOURCE_DIR}/testdata/posture/walk_model.json)
    atomic_test(posture-correct corrected.csv ${D}/posture/walk_model.json
                ${D}/posture/walk_kinect.csv -o @OUT@/corrected.csv)
  endif()
  return()
endif()

# --- script mode: one test
cmake_minimum_required(VERSION 3.16)
set(limit_kb 2)
math(EXPR limit_bytes "${limit_kb} * 1024")
set(old "old content of the target, which must survive\n")

function(fail message)
  message(FATAL_ERROR "${message}\n--- command: ${TOOL} ${ARGS}\n--- rc: ${rc}\n"
                      "--- stderr:\n${err}")
endfunction()

macro(run_tool out_dir prefix)
  string(REPLACE "@OUT@" "${out_dir}" args "${ARGS}")
  string(REPLACE "@DATA@" "${DATA}" args "${args}")
  string(REPLACE "|" ";" args "${args}")
  execute_process(COMMAND ${BASH} -c "${prefix} exec \"$0\" \"$@\"" "${TOOL}" ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORKDIR}")
endmacro()

file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}/full" "${WORKDIR}/out")

# 1. Without the limit: the tool succeeds and writes more than the limit.
run_tool("${WORKDIR}/full" "")
if(NOT rc EQUAL 0)
  fail("the unlimited run failed")
endif()
file(SIZE "${WORKDIR}/full/${TARGET_FILE}" full_size)
if(full_size LESS_EQUAL limit_bytes)
  fail("the output has only ${full_size} bytes, not more than the ${limit_bytes}-byte limit")
endif()

# 2. With the limit, over an existing target.
file(WRITE "${WORKDIR}/out/${TARGET_FILE}" "${old}")
if(MODE STREQUAL "fail")
  run_tool("${WORKDIR}/out" "ulimit -f ${limit_kb}; trap '' XFSZ;")
  if(NOT rc EQUAL 4)
    fail("expected exit code 4 (output not written)")
  endif()
  get_filename_component(tool_name "${TOOL}" NAME_WE)
  if(NOT err MATCHES "^${tool_name}: error: [^\n]+\n$")
    fail("expected exactly one line on stderr, starting '${tool_name}: error: '")
  endif()
else()
  run_tool("${WORKDIR}/out" "ulimit -f ${limit_kb};")
  if(rc MATCHES "^[0-9]+$")
    fail("expected the process to be killed by SIGXFSZ, it exited")
  endif()
endif()

file(READ "${WORKDIR}/out/${TARGET_FILE}" now)
if(NOT now STREQUAL old)
  fail("the old ${TARGET_FILE} was changed")
endif()
file(GLOB left RELATIVE "${WORKDIR}/out" LIST_DIRECTORIES true "${WORKDIR}/out/*" "${WORKDIR}/out/.*")
list(REMOVE_ITEM left "${TARGET_FILE}")
string(REPLACE "." "\\." escaped "${TARGET_FILE}")
foreach(f ${left})
  if(MODE STREQUAL "kill" AND f MATCHES "^\\.${escaped}\\.tmp\\.[0-9]+(\\.[0-9]+)?$")
    file(SIZE "${WORKDIR}/out/${f}" temp_size)
    if(temp_size GREATER limit_bytes)
      fail("the temporary file ${f} is larger than the limit")
    endif()
    continue()
  endif()
  fail("unexpected file left in the output folder: ${f}")
endforeach()
