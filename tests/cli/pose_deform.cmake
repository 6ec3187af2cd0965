# CLI tests of pose-deform (docs/man/pose-deform.md), included by tests/cli/CMakeLists.txt.
# Data: testdata/pose-deform/ (make-testdata.sh): calibration mesh and skeleton, "reach" mocap.
if(NOT TARGET pose-deform)
  return()
endif()
set(P @DATA@/pose-deform)
set(pd pose-deform)
set(ok ${P}/mesh.json --skeleton ${P}/calibration.json --posture ${P}/reach.csv)

cli_test(${pd} "help prints usage on stdout" ARGS --help
  STDOUT_REGEX "MESH.*--skeleton.*--posture.*--frame.*--camera")
cli_test(${pd} "version" ARGS --version STDOUT_REGEX "^pose-deform \\(morphkit\\) 0\\.1\\.0\n$")

# --- valid inputs: a valid posed mesh (self-overlapping source allowed by its depth)
cli_test(${pd} "hand in front of the torso at frame 60"
  ARGS ${ok} --frame 60 -o @OUT@/posed.json --report @OUT@/report.json STDOUT empty
  CHECK1 mesh @OUT@/posed.json
  CHECK2 report @OUT@/report.json tool=\"pose-deform\" inverted=0 camera.scale
         camera.rms_residual overlaps.torso.forearm_right=true)
cli_test(${pd} "a calibration mesh with a hole: deformed, the hole kept (issue 22)"
  ARGS ${P}/mesh_hole.json --skeleton ${P}/calibration.json --posture ${P}/reach.csv --frame 60
       -o @OUT@/posed.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/posed.json --holes 1
  CHECK2 report @OUT@/report.json inverted=0)
cli_test(${pd} "the calibration posture itself is the identity"
  ARGS ${P}/mesh.json --skeleton ${P}/calibration.json --posture @DATA@/pose-deform/reach.csv
       --frame 0 --report @OUT@/report.json -o @OUT@/posed.json
  CHECK1 report @OUT@/report.json inverted=0)
cli_test(${pd} "posture from stdin to stdout" STDIN ${P}/reach.csv
  ARGS ${P}/mesh.json --skeleton ${P}/calibration.json --frame 45 STDOUT nonempty
  CHECK1 mesh @STDOUT@)
cli_test(${pd} "calibration skeleton from stdin" STDIN ${P}/calibration.json
  ARGS ${P}/mesh.json --skeleton - --posture ${P}/reach.csv --frame 60 -o @OUT@/posed.json
  CHECK1 mesh @OUT@/posed.json)
cli_test(${pd} "a bad calibration skeleton from stdin is named <stdin>" RC 3
  STDIN ${P}/bad_skeleton_missing_joint.json
  ARGS ${P}/mesh.json --skeleton - --posture ${P}/reach.csv -o @OUT@/posed.json
  STDERR_REGEX "<stdin>: joints\\.Head: missing")
cli_test(${pd} "given camera instead of a fitted one"
  ARGS ${P}/mesh.json --skeleton ${P}/skeleton_no_posture.json --posture ${P}/reach.csv
       --scale 120.6 --offset 127.5,102.8 --frame 60 -o @OUT@/posed.json
  CHECK1 mesh @OUT@/posed.json)
cli_test(${pd} "pinhole camera, fitted and with a given focal length"
  ARGS ${ok} --frame 60 --camera pinhole -o @OUT@/posed.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/posed.json
  CHECK2 report @OUT@/report.json camera.model=\"pinhole\" camera.rms_residual inverted=0)
cli_test(${pd} "pinhole camera with --focal"
  ARGS ${ok} --frame 60 --camera pinhole --focal 380 --report @OUT@/report.json
       -o @OUT@/posed.json
  CHECK1 report @OUT@/report.json camera.scale=380)
cli_test(${pd} "deterministic: identical bytes on a second run" ARGS ${ok} --frame 60
  REPEAT @STDOUT@)

# --- bad input: exit 3, one line naming the file and the problem, no output
cli_test(${pd} "skeleton that does not match the mesh" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/bad_skeleton_off_body.json --posture ${P}/reach.csv
       -o @OUT@/posed.json
  STDERR_REGEX "bad_skeleton_off_body\\.json: .*outside the calibration shape")
cli_test(${pd} "joint outside the image" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/bad_skeleton_outside_image.json --posture ${P}/reach.csv
       -o @OUT@/posed.json
  STDERR_REGEX "bad_skeleton_outside_image\\.json: joint 'HandLeft' .* outside the 256x256 image")
cli_test(${pd} "joint missing from the skeleton" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/bad_skeleton_missing_joint.json --posture ${P}/reach.csv
       -o @OUT@/posed.json
  STDERR_REGEX "bad_skeleton_missing_joint\\.json: joints\\.Head: missing")
cli_test(${pd} "frame number not in the CSV" RC 3 OUT_EMPTY
  ARGS ${ok} --frame 999 -o @OUT@/posed.json
  STDERR_REGEX "reach\\.csv: no row with frame 999 \\(frames 0 to 62\\)")
cli_test(${pd} "no posture to fit the camera from" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/skeleton_no_posture.json --posture ${P}/reach.csv
       -o @OUT@/posed.json
  STDERR_REGEX "skeleton_no_posture\\.json: no \"posture\" to fit the camera from")
cli_test(${pd} "posture projected outside the image" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/skeleton_no_posture.json --posture ${P}/reach.csv
       --scale 120.6 --offset 400,102.8 -o @OUT@/posed.json
  STDERR_REGEX "reach\\.csv: the posture seen by the camera: joint '.*' .* outside the 256x256 image")
cli_test(${pd} "a posed mesh cannot be posed again" RC 3 OUT_EMPTY
  ARGS ${P}/posed_frame60.json --skeleton ${P}/calibration.json --posture ${P}/reach.csv -o @OUT@/posed.json
  STDERR_REGEX "already posed")
cli_test(${pd} "a Kinect CSV with a bad row" RC 3 OUT_EMPTY
  ARGS ${P}/mesh.json --skeleton ${P}/calibration.json
       --posture @DATA@/posture/field_count.csv -o @OUT@/posed.json
  STDERR_REGEX "field_count\\.csv: line")
cli_test(${pd} "not a mesh" RC 3 OUT_EMPTY
  ARGS @DATA@/polygons/square.json --skeleton ${P}/calibration.json --posture ${P}/reach.csv
       -o @OUT@/posed.json STDERR_REGEX "square\\.json")

# --- usage errors: exit 2
cli_test(${pd} "usage: --scale without --offset" RC 2 ARGS ${ok} --scale 100)
cli_test(${pd} "usage: --focal without pinhole" RC 2 ARGS ${ok} --focal 500)
cli_test(${pd} "usage: both inputs on stdin" RC 2
  ARGS - --skeleton ${P}/calibration.json --posture -)
cli_test(${pd} "usage: no calibration skeleton" RC 2 OUT_EMPTY
  ARGS ${P}/mesh.json --posture ${P}/reach.csv -o @OUT@/posed.json STDERR_REGEX "--skeleton")
cli_test(${pd} "usage: --skeleton from stdin with the posture on stdin too" RC 2
  ARGS ${P}/mesh.json --skeleton - STDERR_REGEX "at most one of them can be - \\(stdin\\)")

# --- the chain: pose-deform | arap-interp | morph-render, depth carried into the frames
if(TARGET arap-interp AND TARGET morph-render)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${pd}/chain)
  set(name "cli: ${pd}: pipeline pose-deform | arap-interp | morph-render --color-by part")
  add_test(NAME "${name}"
    COMMAND sh -c "set -e; rm -rf '${work}'; mkdir -p '${work}'; \
'${cli_bin}/pose-deform' '${PROJECT_SOURCE_DIR}/testdata/pose-deform/mesh.json' \
  --skeleton '${PROJECT_SOURCE_DIR}/testdata/pose-deform/calibration.json' \
  --posture '${PROJECT_SOURCE_DIR}/testdata/pose-deform/reach.csv' --frame 60 \
| '${cli_bin}/arap-interp' - --frames 5 -o '${work}/frames.json'; \
grep -q '\"depth\": \\[' '${work}/frames.json'; grep -q '\"part_names\": \\[\"torso\"' '${work}/frames.json'; \
'${cli_bin}/morph-render' '${work}/frames.json' --color-by part --size 128x128 \
  --sheet '${work}/sheet.png' -o '${work}/f_%02d.png'; test -s '${work}/sheet.png' && test -s '${work}/f_04.png'")
  set_tests_properties("${name}" PROPERTIES LABELS "cli;${pd}")
endif()
