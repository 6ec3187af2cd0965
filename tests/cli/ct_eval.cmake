# CLI tests of ct-eval (docs/man/ct-eval.md), included by tests/cli/CMakeLists.txt.
if(NOT TARGET ct-eval)
  return()
endif()
set(R @DATA@/ct-refine)
set(ce ct-eval)

cli_test(${ce} "help prints usage on stdout" ARGS --help STDOUT_REGEX "MESH.*--require.*--histogram")
cli_test(${ce} "version" ARGS --version STDOUT_REGEX "^ct-eval \\(morphkit\\) 0\\.1\\.0\n$")

cli_test(${ce} "metrics of a mesh"
  ARGS ${R}/comb_star.json -o @OUT@/metrics.json STDOUT empty
  CHECK1 report @OUT@/metrics.json "type=\"mesh_evaluation\"" version=1 vertices steiner_points
         triangles=16 min_angle pct_le_10 pct_le_15 pct_le_20 source.min_angle source.mean_angle
         source.pct_le_20 source.corner_limit target.min_angle target.corner_limit
         edge_deformation.mean edge_deformation.p50 edge_deformation.p90 edge_deformation.p99
         edge_deformation.histogram.bin_width edge_deformation.histogram.counts
         area_ratio.mean area_ratio.p90 angle_change.mean angle_change.max)
cli_test(${ce} "metrics on stdout, mesh from stdin" STDIN ${R}/l_notched.json ARGS -
  STDOUT_REGEX "\"type\": \"mesh_evaluation\"")
cli_test(${ce} "requirements that hold exit 0"
  ARGS ${R}/l_notched.json --require "min_angle>=1" --require "steiner<=200"
       --require "triangles == 4" -o @OUT@/metrics.json
  CHECK1 report @OUT@/metrics.json triangles=4)
cli_test(${ce} "a failing requirement exits 1 and names it" RC 1
  ARGS ${R}/l_notched.json --require "steiner<=200" --require "min_angle>=50"
  STDERR_REGEX "min_angle>=50")
cli_test(${ce} "a failing requirement still writes the metrics file" RC 1
  ARGS ${R}/l_notched.json --require "pct_le_20<=0" -o @OUT@/metrics.json
  FILES @OUT@/metrics.json STDERR_REGEX "pct_le_20<=0")
cli_test(${ce} "pictures"
  ARGS ${R}/comb_star.json -o @OUT@/metrics.json --picture @OUT@/meshes.png
       --histogram @OUT@/e.png --per-triangle
  FILES @OUT@/meshes.png @OUT@/e.png CHECK1 report @OUT@/metrics.json edge_deformation.per_triangle)
cli_test(${ce} "picture coloured by the edge deformation E"
  ARGS ${R}/comb_star.json -o @OUT@/metrics.json --picture @OUT@/e_meshes.png --color-by distortion
  FILES @OUT@/e_meshes.png)
cli_test(${ce} "usage: unknown --color-by" RC 2
  ARGS ${R}/comb_star.json --picture @OUT@/x.png --color-by beauty STDERR_REGEX "color-by")
cli_test(${ce} "deterministic" ARGS ${R}/comb_star.json REPEAT @STDOUT@)
cli_test(${ce} "--modulus-bound writes the bound"
  ARGS ${R}/comb_star.json --modulus-bound -o @OUT@/metrics.json
  CHECK1 report @OUT@/metrics.json modulus_bound.distortion modulus_bound.vertices
         modulus_bound.angle)
cli_test(${ce} "--modulus-bound refuses more than 32 input vertices" RC 3 OUT_EMPTY
  ARGS @DATA@/arap-interp/human_airplane.json --modulus-bound -o @OUT@/metrics.json
  STDERR_REGEX "human_airplane\\.json: .*at most 32")

foreach(bad flipped_triangle index_out_of_range mismatched_counts not_a_disk malformed)
  cli_test(${ce} "bad mesh: ${bad}" RC 3 OUT_EMPTY
    ARGS ${R}/${bad}.json -o @OUT@/metrics.json STDERR_REGEX "${bad}\\.json")
endforeach()
cli_test(${ce} "usage: unknown --require key" RC 2
  ARGS ${R}/l_notched.json --require "beauty>=3" STDERR_REGEX "beauty")
cli_test(${ce} "usage: --require without an operator" RC 2
  ARGS ${R}/l_notched.json --require "min_angle")
