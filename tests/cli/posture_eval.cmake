# CLI tests of posture-eval (docs/man/posture-eval.md), included by tests/cli/CMakeLists.txt.
set(D @DATA@/posture)
set(pe posture-eval)

cli_test(${pe} "help prints usage on stdout" ARGS --help STDOUT_REGEX "--plot.*--trajectory")
cli_test(${pe} "version" ARGS --version STDOUT_REGEX "^posture-eval \\(morphkit\\) 0\\.1\\.0\n$")

cli_test(${pe} "the truth against itself is 0 cm"
  ARGS ${D}/walk_mocap.csv ${D}/walk_mocap.csv --report @OUT@/r.json
  STDOUT_REGEX "^error \\(cm, eq\\. 5\\.23\\)  file\n +0\\.000  [^\n]*walk_mocap\\.csv\n"
  CHECK1 report @OUT@/r.json frames=60 inputs.0.error_cm=0 inputs.0.joints_cm.HandRight=0)
cli_test(${pe} "the truth against itself has no mean offset"
  ARGS ${D}/walk_mocap.csv ${D}/walk_mocap.csv
  STDOUT_REGEX "\nmean offset \\(cm\\)[^\n]*error without it\n\\[1\\] +0\\.000 +0\\.000 +0\\.000 +0\\.000\n$")
cli_test(${pe} "raw Kinect: table, JSON, per-frame plot and trajectory"
  ARGS ${D}/walk_kinect.csv ${D}/walk_mocap.csv --report @OUT@/r.json --plot @OUT@/e.png
       --trajectory HandRight @OUT@/t.png
  STDOUT_REGEX "\n +6\\.[0-9]+  [^\n]*walk_kinect\\.csv\n.*HandRight +[0-9.]+\n"
  FILES @OUT@/e.png @OUT@/t.png CHECK1 report @OUT@/r.json type="posture_evaluation" version=1
  CHECK2 png @OUT@/e.png --min-width 900 --min-height 420)
# Three legend entries per input and the truth: the picture grows until they all fit.
cli_test(${pe} "the trajectory picture is tall enough for its legend"
  ARGS ${D}/walk_kinect.csv ${D}/walk_kinect.csv ${D}/walk_kinect.csv ${D}/walk_mocap.csv
       --trajectory HandRight @OUT@/t.png
  FILES @OUT@/t.png CHECK1 png @OUT@/t.png --min-width 900 --min-height 640)
cli_test(${pe} "several inputs, one from stdin" STDIN ${D}/walk_kinect.csv
  ARGS - ${D}/walk_mocap.csv ${D}/walk_mocap.csv --plot @OUT@/e.png
  STDOUT_REGEX "stdin|-\n" FILES @OUT@/e.png)
cli_test(${pe} "deterministic report" ARGS ${D}/walk_kinect.csv ${D}/walk_mocap.csv
  --report @OUT@/r.json REPEAT @OUT@/r.json @STDOUT@)

cli_test(${pe} "bad input: frame counts differ" RC 3
  ARGS ${D}/walk_kinect.csv ${D}/short_mocap.csv STDERR_REGEX "walk_kinect\\.csv: .*60 and 59")
cli_test(${pe} "bad input: malformed CSV names the line" RC 3 OUT_EMPTY
  ARGS ${D}/field_count.csv ${D}/walk_mocap.csv --report @OUT@/r.json
  STDERR_REGEX "field_count\\.csv: line [0-9]+")
cli_test(${pe} "bad input: NaN in an evaluated file" RC 3
  ARGS ${D}/nan.csv ${D}/walk_mocap.csv STDERR_REGEX "nan\\.csv: line [0-9]+")
cli_test(${pe} "usage: only one file" RC 2 ARGS ${D}/walk_mocap.csv)
cli_test(${pe} "usage: unknown trajectory joint" RC 2
  ARGS ${D}/walk_kinect.csv ${D}/walk_mocap.csv --trajectory Tail @OUT@/t.png
  STDERR_REGEX "Tail")
cli_test(${pe} "unwritable --plot" RC 4
  ARGS ${D}/walk_kinect.csv ${D}/walk_mocap.csv --plot /nonexistent-dir/e.png
  STDERR_REGEX "/nonexistent-dir/e\\.png")
cli_test(posture-eval "--no-truth: plausibility of the raw file and a correction, JSON report"
  ARGS --no-truth @DATA@/posture/walk_kinect.csv @DATA@/posture/walk_mocap.csv
       --report @OUT@/p.json
  STDOUT_REGEX "bone var \\(%\\)  asymmetry \\(%\\)  jitter \\(mm\\)  displacement \\(cm\\)  file\n[^\n]* 0\\.000  [^\n]*walk_kinect\\.csv\n"
  FILES @OUT@/p.json CHECK1 report @OUT@/p.json version=1)
cli_test(posture-eval "usage: one file without --no-truth" RC 2
  ARGS @DATA@/posture/walk_kinect.csv STDERR_REGEX "--no-truth")
cli_test(posture-eval "usage: --no-truth with --plot" RC 2
  ARGS --no-truth @DATA@/posture/walk_kinect.csv --plot @OUT@/p.png)
