# CLI tests of posture-correct (docs/man/posture-correct.md), included by tests/cli/CMakeLists.txt.
# walk_model.json: posture-train --pair walk_kinect.csv walk_mocap.csv --regions 2 --samples 6.
set(D @DATA@/posture)
set(pc posture-correct)
set(M ${D}/walk_model.json)

cli_test(${pc} "help prints usage on stdout" ARGS --help STDOUT_REGEX "--incremental.*--save-model")
cli_test(${pc} "version" ARGS --version STDOUT_REGEX "^posture-correct \\(morphkit\\) 0\\.1\\.0\n$")

cli_test(${pc} "corrects a file to stdout, mocap columns"
  ARGS ${M} ${D}/walk_kinect.csv
  STDOUT_REGEX "^frame,time,HipCenter_x,HipCenter_y,HipCenter_z,Spine_x,[^\n]*FootRight_z\n0,0,")
cli_test(${pc} "reads the Kinect stream from stdin, writes -o and a report"
  STDIN ${D}/walk_kinect.csv ARGS ${M} - -o @OUT@/c.csv --report @OUT@/r.json STDOUT empty
  FILES @OUT@/c.csv CHECK1 report @OUT@/r.json frames=60 appended=0)
cli_test(${pc} "--with-reliability adds a column per joint"
  ARGS ${M} ${D}/walk_kinect.csv --with-reliability
  STDOUT_REGEX "HipCenter_z,HipCenter_reliability,Spine_x.*FootRight_reliability\n")
cli_test(${pc} "not-tracked and NaN joints, also on the first frame"
  ARGS ${M} ${D}/walk_kinect_missing.csv -o @OUT@/c.csv --report @OUT@/r.json
  CHECK1 report @OUT@/r.json frames=60)
cli_test(${pc} "a mocap CSV (no states) is all tracked"
  ARGS ${M} ${D}/walk_mocap.csv -o @OUT@/c.csv FILES @OUT@/c.csv)
foreach(method mean-offset knn)
  cli_test(${pc} "baseline --method ${method}"
    ARGS ${M} ${D}/walk_kinect.csv --method ${method} --w-temporal 0 --w-reliability 0
         -o @OUT@/c.csv FILES @OUT@/c.csv)
endforeach()
foreach(filter holt one-euro)
  cli_test(${pc} "--method ${filter} filters without a model"
    ARGS ${D}/walk_kinect.csv --method ${filter} -o @OUT@/c.csv --report @OUT@/r.json
    FILES @OUT@/c.csv CHECK1 report @OUT@/r.json frames=60 "options.method=\"${filter}\"")
  cli_test(${pc} "--method ${filter} reads stdin" STDIN ${D}/walk_kinect.csv
    ARGS --method ${filter} STDOUT_REGEX "^frame,time,HipCenter_x,[^\n]*FootRight_z\n0,0,")
  cli_test(${pc} "usage: --method ${filter} with a model" RC 2
    ARGS ${M} ${D}/walk_kinect.csv --method ${filter} STDERR_REGEX "takes no model")
  cli_test(${pc} "usage: --method ${filter} --incremental" RC 2
    ARGS ${D}/walk_kinect.csv --method ${filter} --incremental STDERR_REGEX "--incremental")
endforeach()
cli_test(${pc} "usage: Holt smoothing out of range" RC 2
  ARGS ${D}/walk_kinect.csv --method holt --holt-smoothing 1)
cli_test(${pc} "--reference-output and --novelty-scale"
  ARGS ${M} ${D}/walk_kinect.csv --reference-output --novelty-scale 4 -o @OUT@/c.csv
  FILES @OUT@/c.csv)
cli_test(${pc} "--streaming and --fallback-novelty"
  ARGS ${M} ${D}/walk_kinect_missing.csv --streaming --fallback-novelty 4
       -o @OUT@/c.csv --report @OUT@/r.json CHECK1 report @OUT@/r.json frames=60)
cli_test(${pc} "--thesis-weights and --nearest"
  ARGS ${M} ${D}/walk_kinect.csv --thesis-weights --nearest 2 -o @OUT@/c.csv FILES @OUT@/c.csv)
cli_test(${pc} "--incremental learns and saves a model that reads back"
  ARGS ${M} ${D}/walk_kinect.csv --incremental --confident-reliability 0.5
       --confident-variance 1 -o @OUT@/c.csv --save-model @OUT@/m.json --report @OUT@/r.json
  FILES @OUT@/m.json CHECK1 report @OUT@/m.json options.incremental=true)
cli_test(${pc} "deterministic: identical bytes on a second run"
  ARGS ${M} ${D}/walk_kinect.csv --incremental -o @OUT@/c.csv --save-model @OUT@/m.json
  REPEAT @OUT@/c.csv @OUT@/m.json)

# --- bad input: exit 3, one line naming the file (and the line for CSV errors)
foreach(bad missing_column duplicated_column unknown_joint time_not_increasing field_count)
  cli_test(${pc} "bad input: ${bad}" RC 3 OUT_EMPTY
    ARGS ${M} ${D}/${bad}.csv -o @OUT@/c.csv STDERR_REGEX "${bad}\\.csv: line [0-9]+")
endforeach()
cli_test(${pc} "bad input: a model of another skeleton is refused" RC 3 OUT_EMPTY
  ARGS ${D}/other_skeleton_model.json ${D}/walk_kinect.csv -o @OUT@/c.csv
  STDERR_REGEX "other_skeleton_model\\.json: joints\\[0\\]: expected \"HipCenter\"")
cli_test(${pc} "bad input: a skeleton CSV as the model" RC 3 OUT_EMPTY
  ARGS ${D}/walk_kinect.csv ${D}/walk_kinect.csv -o @OUT@/c.csv STDERR_REGEX "walk_kinect\\.csv")
cli_test(${pc} "bad input: missing file" RC 3 OUT_EMPTY
  ARGS ${M} ${D}/no_such.csv -o @OUT@/c.csv STDERR_REGEX "no_such\\.csv")

# --- usage errors: exit 2; unwritable output: exit 4
cli_test(${pc} "usage: no model" RC 2 ARGS STDERR_REGEX "MODEL")
cli_test(${pc} "usage: unknown method" RC 2 ARGS ${M} ${D}/walk_kinect.csv --method forest)
cli_test(${pc} "usage: two inputs from stdin" RC 2 ARGS - - STDERR_REGEX "stdin")
cli_test(${pc} "usage: negative weight" RC 2 ARGS ${M} ${D}/walk_kinect.csv --w-temporal -1)
cli_test(${pc} "unwritable -o" RC 4
  ARGS ${M} ${D}/walk_kinect.csv -o /nonexistent-dir/c.csv STDERR_REGEX "/nonexistent-dir/c\\.csv")

# --- precision weights (the default) against fixed weights
cli_test(${pc} "--fixed-weights is recorded in the report"
  ARGS ${M} ${D}/walk_kinect.csv --fixed-weights -o @OUT@/c.csv --report @OUT@/r.json
  CHECK1 report @OUT@/r.json options.precision_weights=false frames=60)
cli_test(${pc} "precision weights by default"
  ARGS ${M} ${D}/walk_kinect.csv -o @OUT@/c.csv --report @OUT@/r.json
  CHECK1 report @OUT@/r.json options.precision_weights=true)
cli_test(${pc} "usage: --temporal-memory out of range" RC 2
  ARGS ${M} ${D}/walk_kinect.csv --temporal-memory 0)
cli_test(${pc} "--temporal-damping 1 (eq. 5.20) is recorded in the report"
  ARGS ${M} ${D}/walk_kinect.csv --temporal-damping 1 -o @OUT@/c.csv --report @OUT@/r.json
  CHECK1 report @OUT@/r.json options.temporal_damping=1)
cli_test(${pc} "usage: --temporal-damping out of range" RC 2
  ARGS ${M} ${D}/walk_kinect.csv --temporal-damping 1.5)
