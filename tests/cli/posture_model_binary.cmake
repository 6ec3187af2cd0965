# CLI tests of the binary posture model (docs/formats.md, "Posture model binary"): posture-train
# and posture-correct --save-model write it for a .mkgp name, posture-correct reads either format
# by content. Included by tests/cli/CMakeLists.txt. The correcting tests use the models trained
# here, through CTest fixtures (ctest -R mkgp runs the training first).
set(D @DATA@/posture)
set(W ${CMAKE_CURRENT_BINARY_DIR}/work)
set(small --regions 2 --samples 6)

cli_test(posture-train "mkgp: trains a binary model for a .mkgp name"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} -o @OUT@/model.mkgp
       --report @OUT@/r.json
  CHECK1 gp-model @OUT@/model.mkgp --binary REPEAT @OUT@/model.mkgp)
cli_test(posture-train "mkgp: the same training to JSON"
  ARGS --pair ${D}/walk_kinect.csv ${D}/walk_mocap.csv ${small} -o @OUT@/model.json)
set(mkgp "${W}/posture-train/mkgp: trains a binary model for a .mkgp name/out/model.mkgp")
set(json "${W}/posture-train/mkgp: the same training to JSON/out/model.json")
set_tests_properties("cli: posture-train: mkgp: trains a binary model for a .mkgp name"
  "cli: posture-train: mkgp: the same training to JSON" PROPERTIES FIXTURES_SETUP mkgp_models)

cli_test(posture-correct "mkgp: corrects and learns with the JSON model"
  ARGS ${json} ${D}/walk_kinect.csv --incremental -o @OUT@/c.csv --save-model @OUT@/m.json)
set(json_out "${W}/posture-correct/mkgp: corrects and learns with the JSON model/out")
cli_test(posture-correct "mkgp: a binary model corrects and learns exactly as the JSON model"
  ARGS ${mkgp} ${D}/walk_kinect.csv --incremental -o @OUT@/c.csv --save-model @OUT@/m.mkgp
  CHECK1 gp-model ${mkgp} --same-as ${json}
  CHECK2 same @OUT@/c.csv ${json_out}/c.csv
  CHECK3 gp-model @OUT@/m.mkgp --binary --same-as ${json_out}/m.json
  REPEAT @OUT@/c.csv @OUT@/m.mkgp)
cli_test(posture-correct "mkgp: a binary model from stdin" STDIN ${mkgp}
  ARGS - ${D}/walk_kinect.csv -o @OUT@/c.csv
  FILES @OUT@/c.csv)
set_tests_properties("cli: posture-correct: mkgp: corrects and learns with the JSON model"
  PROPERTIES FIXTURES_REQUIRED mkgp_models FIXTURES_SETUP mkgp_json_output)
set_tests_properties("cli: posture-correct: mkgp: a binary model corrects and learns exactly as the JSON model"
  PROPERTIES FIXTURES_REQUIRED "mkgp_models;mkgp_json_output")
set_tests_properties("cli: posture-correct: mkgp: a binary model from stdin"
  PROPERTIES FIXTURES_REQUIRED mkgp_models)

cli_test(posture-correct "mkgp: --save-model converts a JSON model to binary"
  ARGS ${D}/walk_model.json ${D}/walk_kinect.csv -o @OUT@/c.csv --save-model @OUT@/m.mkgp
  CHECK1 gp-model @OUT@/m.mkgp --binary --same-as ${D}/walk_model.json)
# truncated_model.mkgp: the first 3000 bytes of walk_model.json saved as .mkgp.
cli_test(posture-correct "mkgp: bad input: a truncated binary model" RC 3 OUT_EMPTY
  ARGS ${D}/truncated_model.mkgp ${D}/walk_kinect.csv -o @OUT@/c.csv
  STDERR_REGEX "truncated_model\\.mkgp: models\\[[0-9]+\\]\\.regions\\[[0-9]+\\]\\.[a-z]+(\\[[0-9]+\\])?: truncated: needs [0-9]+ bytes")
