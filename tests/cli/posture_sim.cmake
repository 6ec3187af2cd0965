# CLI tests of posture-sim (docs/man/posture-sim.md), included by tests/cli/CMakeLists.txt.
set(ps posture-sim)
cli_test(${ps} "writes a pair of CSVs"
  ARGS --motion turn --seconds 1 -k @OUT@/k.csv -m @OUT@/m.csv FILES @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "deterministic for a seed"
  ARGS --motion wave --seconds 1 --seed 4 -k @OUT@/k.csv -m @OUT@/m.csv REPEAT @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "usage: no outputs" RC 2 ARGS --motion walk)
cli_test(${ps} "usage: unknown motion" RC 2 ARGS --motion dance -k @OUT@/k.csv -m @OUT@/m.csv)
cli_test(${ps} "calibrate: missing folder" RC 3 ARGS --calibrate @OUT@/no_such_dir STDERR_REGEX "no_such_dir")
foreach(motion calibrate reach hide cross)
  cli_test(${ps} "motion ${motion}"
    ARGS --motion ${motion} --seconds 2 -k @OUT@/k.csv -m @OUT@/m.csv FILES @OUT@/k.csv @OUT@/m.csv)
endforeach()
cli_test(${ps} "silhouette and calibration skeleton"
  ARGS --motion calibrate --seconds 0.1 --silhouette @OUT@/s.png --calibration-skeleton @OUT@/s.json
       --image-size 200x300
  FILES @OUT@/s.png @OUT@/s.json REPEAT @OUT@/s.png @OUT@/s.json)
cli_test(${ps} "silhouette: --frame beyond the motion" RC 3 OUT_EMPTY
  ARGS --motion reach --seconds 1 --frame 30 --silhouette @OUT@/s.png STDERR_REGEX "--frame 30")
cli_test(${ps} "usage: --calibration-skeleton needs --silhouette" RC 2
  ARGS --motion calibrate --calibration-skeleton @OUT@/s.json)
cli_test(${ps} "usage: bad --image-size" RC 2
  ARGS --motion calibrate --silhouette @OUT@/s.png --image-size 10x10)
cli_test(${ps} "the old Kinect model: --inferred-jitter 0 --confusion-tracked"
  ARGS --motion turn --seconds 1 --inferred-jitter 0 --confusion-tracked
       -k @OUT@/k.csv -m @OUT@/m.csv
  FILES @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "usage: negative --inferred-jitter" RC 2
  ARGS --motion walk --inferred-jitter -1 -k @OUT@/k.csv -m @OUT@/m.csv)
set(clips @DATA@/posture/clips)
cli_test(${ps} "clip: ASF/AMC with the .asf beside it"
  ARGS --clip ${clips}/tiny.amc --clip-rate 30 -k @OUT@/k.csv -m @OUT@/m.csv
  FILES @OUT@/k.csv @OUT@/m.csv REPEAT @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "clip: ASF/AMC with --asf"
  ARGS --clip ${clips}/tiny.amc --asf ${clips}/tiny.asf -k @OUT@/k.csv -m @OUT@/m.csv
  FILES @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "clip: V3D"
  ARGS --clip ${clips}/tiny.v3d --clip-rate 30 -k @OUT@/k.csv -m @OUT@/m.csv
  FILES @OUT@/k.csv @OUT@/m.csv REPEAT @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "clip: a wrong value count in the AMC" RC 3 OUT_EMPTY
  ARGS --clip ${clips}/bad_count.amc -k @OUT@/k.csv -m @OUT@/m.csv
  STDERR_REGEX "bad_count.amc: line 18: bone 'lfemur' needs 3 values, got 2")
cli_test(${ps} "clip: a non-number in the V3D" RC 3 OUT_EMPTY
  ARGS --clip ${clips}/bad_number.v3d -k @OUT@/k.csv -m @OUT@/m.csv
  STDERR_REGEX "bad_number.v3d: line 7: column 64 \\(LHand Z\\): not a finite number: 'high'")
cli_test(${ps} "clip: unknown extension" RC 3 OUT_EMPTY
  ARGS --clip @DATA@/posture/README.md -k @OUT@/k.csv -m @OUT@/m.csv
  STDERR_REGEX "unknown mocap clip extension '.md'")
cli_test(${ps} "usage: --clip with --bvh" RC 2
  ARGS --clip ${clips}/tiny.v3d --bvh ${clips}/tiny.v3d -k @OUT@/k.csv -m @OUT@/m.csv)
cli_test(${ps} "usage: --asf without --clip" RC 2
  ARGS --asf ${clips}/tiny.asf -k @OUT@/k.csv -m @OUT@/m.csv)
cli_test(${ps} "--random-errors: -v prints the drawn model"
  ARGS --motion walk --seconds 1 --seed 9 --random-errors -k @OUT@/k.csv -m @OUT@/m.csv -v
  STDERR any STDERR_REGEX "error model: jitter [0-9.e-]+ m, bone drift")
cli_test(${ps} "--random-errors: deterministic for a seed"
  ARGS --motion walk --seconds 1 --seed 9 --random-errors -k @OUT@/k.csv -m @OUT@/m.csv
  REPEAT @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "another body: --body-scale, --arm-scale, --leg-scale"
  ARGS --motion wave --seconds 1 --body-scale 0.85 --arm-scale 1.1 --leg-scale 0.9
       -k @OUT@/k.csv -m @OUT@/m.csv FILES @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "usage: --body-scale out of range" RC 2
  ARGS --motion walk --body-scale 3 -k @OUT@/k.csv -m @OUT@/m.csv)
