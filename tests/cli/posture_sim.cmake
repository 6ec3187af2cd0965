# CLI tests of posture-sim (docs/man/posture-sim.md), included by tests/cli/CMakeLists.txt.
set(ps posture-sim)
cli_test(${ps} "writes a pair of CSVs"
  ARGS --motion turn --seconds 1 -k @OUT@/k.csv -m @OUT@/m.csv FILES @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "deterministic for a seed"
  ARGS --motion wave --seconds 1 --seed 4 -k @OUT@/k.csv -m @OUT@/m.csv REPEAT @OUT@/k.csv @OUT@/m.csv)
cli_test(${ps} "usage: no outputs" RC 2 ARGS --motion walk)
cli_test(${ps} "usage: unknown motion" RC 2 ARGS --motion dance -k @OUT@/k.csv -m @OUT@/m.csv)
cli_test(${ps} "calibrate: missing folder" RC 3 ARGS --calibrate @OUT@/no_such_dir STDERR_REGEX "no_such_dir")
