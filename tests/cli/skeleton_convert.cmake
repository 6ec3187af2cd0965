# CLI tests of skeleton-convert (docs/man/skeleton-convert.md), included by tests/cli/CMakeLists.txt.
set(sc skeleton-convert)
set(in @DATA@/skeleton-convert)
cli_test(${sc} "kinect2 rows to stdout"
  ARGS ${in}/kinect2.txt --from kinect2
  STDOUT_REGEX "^frame,time,HipCenter_x,HipCenter_y,HipCenter_z,HipCenter_state,Spine_x,.*\n0,0,0,-0.1,2.5,2,.*\n2,0.0666667,"
  REPEAT @STDOUT@)
cli_test(${sc} "azure rows with a joint map to a file"
  ARGS ${in}/azure.csv --from azure --joint-map ${in}/joint_map.json -o @OUT@/a.csv
  FILES @OUT@/a.csv REPEAT @OUT@/a.csv)
cli_test(${sc} "usage: --from is required" RC 2 ARGS ${in}/kinect2.txt)
cli_test(${sc} "usage: unknown --from" RC 2 ARGS ${in}/kinect2.txt --from kinect3)
cli_test(${sc} "usage: --joint-map with utkinect" RC 2
  ARGS ${in}/kinect2.txt --from utkinect --joint-map ${in}/joint_map.json)
cli_test(${sc} "usage: --rate with kinect2" RC 2 ARGS ${in}/kinect2.txt --from kinect2 --rate 30)
cli_test(${sc} "missing input" RC 3 ARGS ${in}/nope.txt --from kinect2 STDERR_REGEX "nope.txt")
cli_test(${sc} "bad input: a wrong field count" RC 3 OUT_EMPTY
  ARGS ${in}/kinect2_field_count.txt --from kinect2 -o @OUT@/k.csv
  STDERR_REGEX "kinect2_field_count.txt: line 3: expected 101 fields")
cli_test(${sc} "bad input: not a finite number" RC 3 OUT_EMPTY
  ARGS ${in}/azure_inf.csv --from azure -o @OUT@/a.csv
  STDERR_REGEX "azure_inf.csv: line 3: column 35 \\(HandLeft_y\\): not a finite number: 'inf'")
cli_test(${sc} "bad input: unknown joint in the joint map" RC 3 OUT_EMPTY
  ARGS ${in}/azure.csv --from azure --joint-map ${in}/joint_map_unknown_source.json -o @OUT@/a.csv
  STDERR_REGEX "joint_map_unknown_source.json: line 7, column 17: joints.HandLeft: no Azure Kinect joint 'FingerLeft'")
cli_test(${sc} "bad input: a joint map key that is not a Kinect joint" RC 3 OUT_EMPTY
  ARGS ${in}/azure.csv --from azure --joint-map ${in}/joint_map_unknown_kinect.json -o @OUT@/a.csv
  STDERR_REGEX "line 7, column 5: joints.Nose: unknown Kinect joint")
cli_test(${sc} "bad input: a Kinect v2 file read as msr-action3d" RC 3 OUT_EMPTY
  ARGS ${in}/kinect2.txt --from msr-action3d -o @OUT@/a.csv
  STDERR_REGEX "kinect2.txt: line 1: expected 4 fields")
