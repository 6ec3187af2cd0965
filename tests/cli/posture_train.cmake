# CLI tests of posture-train (docs/man/posture-train.md), included by tests/cli/CMakeLists.txt.
set(D @DATA@/posture)
set(pt posture-train)
set(small --regions 4 --samples 10)

cli_test(${pt} "help prints usage on stdout" ARGS --help STDOUT_REGEX "--pair.*--regions")
cli_test(${pt} "version" ARGS --version STDOUT_REGEX "^posture-train \\(morphkit\\) 0\\.1\\.0\n$")

cli_test(${pt} "trains on one pair, with a report"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} -o @OUT@/model.json
       --report @OUT@/report.json
  FILES @OUT@/model.json @OUT@/report.json)
cli_test(${pt} "a Kinect file without state columns counts as all tracked"
  ARGS --pair ${D}/walk_mocap.csv ${D}/walk_mocap.csv ${small} -o @OUT@/model.json
  FILES @OUT@/model.json CHECK1 report @OUT@/model.json type="posture_model" version=2)
cli_test(${pt} "pairs from a list file"
  ARGS --list ${D}/pairs.txt ${small} -o @OUT@/model.json FILES @OUT@/model.json)
cli_test(${pt} "full GP with budgeting"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv --full --budget 0.5 -o @OUT@/model.json
  FILES @OUT@/model.json)
cli_test(${pt} "deterministic: identical model bytes on a second run"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} --seed 5 -o @OUT@/model.json
  REPEAT @OUT@/model.json)

# --- bad input: exit 3, one line naming the file, no output file
cli_test(${pt} "bad input: unequal row counts" RC 3 OUT_EMPTY
  ARGS --pair ${D}/walk_kinect.csv ${D}/short_mocap.csv ${small} -o @OUT@/model.json
       --report @OUT@/report.json
  STDERR_REGEX "walk_kinect\\.csv: 60 rows but .*short_mocap\\.csv has 59")
foreach(bad missing_column duplicated_column unknown_joint nan time_not_increasing field_count)
  cli_test(${pt} "bad input: ${bad}" RC 3 OUT_EMPTY
    ARGS --pair ${D}/walk_kinect.csv ${D}/${bad}.csv ${small} -o @OUT@/model.json
    STDERR_REGEX "${bad}\\.csv: line [0-9]+")
endforeach()
cli_test(${pt} "bad input: fewer samples than regions" RC 3 OUT_EMPTY
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv --regions 100 -o @OUT@/model.json
  STDERR_REGEX "walk_kinect\\.csv: .*at least 100 samples")
cli_test(${pt} "bad input: missing file" RC 3 OUT_EMPTY
  ARGS --pair ${D}/walk_kinect.csv ${D}/no_such.csv -o @OUT@/model.json STDERR_REGEX "no_such\\.csv")

# --- usage errors: exit 2
cli_test(${pt} "usage: no pair" RC 2 ARGS -o @OUT@/model.json)
cli_test(${pt} "usage: --pair with one file" RC 2 ARGS --pair ${D}/walk_kinect.csv -o @OUT@/model.json)
cli_test(${pt} "usage: no -o" RC 2 ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv)

cli_test(${pt} "unwritable -o" RC 4
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} -o /nonexistent-dir/m.json
  STDERR_REGEX "/nonexistent-dir/m\\.json")
cli_test(${pt} "usage: two inputs from stdin" RC 2 ARGS --pair - - -o @OUT@/model.json STDERR_REGEX "stdin")
cli_test(${pt} "Kinect file from stdin" STDIN ${D}/walk_kinect.csv
  ARGS --pair - ${D}/walk_mocap.csv ${small} -o @OUT@/model.json FILES @OUT@/model.json)
cli_test(${pt} "--max-iterations caps the fit and is stored"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} --max-iterations 3
       -o @OUT@/model.json
  CHECK1 report @OUT@/model.json options.max_iterations=3)
