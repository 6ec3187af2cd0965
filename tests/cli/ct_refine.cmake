# CLI tests of ct-refine (docs/man/ct-refine.md), included by tests/cli/CMakeLists.txt.
if(NOT TARGET ct-refine)
  return()
endif()
set(R @DATA@/ct-refine)
set(cr ct-refine)

cli_test(${cr} "help prints usage on stdout" ARGS --help STDOUT_REGEX "MESH.*--min-angle.*--keep-boundary")
cli_test(${cr} "version" ARGS --version STDOUT_REGEX "^ct-refine \\(morphkit\\) 0\\.1\\.0\n$")

# --- valid inputs: a valid mesh out, nothing on stderr
cli_test(${cr} "refines comb vs star"
  ARGS ${R}/comb_star.json -o @OUT@/mesh.json --report @OUT@/report.json STDOUT empty
  CHECK1 mesh @OUT@/mesh.json --input-vertices 12
  CHECK2 report @OUT@/report.json tool=\"ct-refine\" !valid stop_reason target_met
         source.min_angle target.min_angle source.corner_limit target.corner_limit
         input.source.min_angle stats.flips stats.splits stats.collapses stats.moves stats.polishes steiner_points
         compatible_corner_limit remeshed subdivisions seconds)
cli_test(${cr} "mesh from stdin to stdout" STDIN ${R}/l_notched.json ARGS - STDOUT nonempty
  CHECK1 mesh @STDOUT@ --input-vertices 6)
cli_test(${cr} "--keep-boundary adds no boundary point"
  ARGS ${R}/comb_star.json --keep-boundary -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json
  CHECK2 report @OUT@/report.json stats.boundary_splits=0)
# In 20 rounds the local operations alone miss regression_sliver_split's target (its compatible
# corner limit); the run from a remeshing meets it.
cli_test(${cr} "the second run from a remeshing meets what the local operations miss"
  ARGS ${R}/regression_sliver_split.json --max-iterations 20 -o @OUT@/mesh.json
       --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json
  CHECK2 report @OUT@/report.json remeshed=true target_met=true)
cli_test(${cr} "--no-remesh --subdivisions 0: only the local operations"
  ARGS ${R}/regression_sliver_split.json --max-iterations 20 --no-remesh --subdivisions 0
       -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json
  CHECK2 report @OUT@/report.json remeshed=false subdivisions=0 target_met=false)
# The same 20 local rounds from that result subdivided meet the target.
cli_test(${cr} "--subdivisions: the run from the subdivided mesh meets what they miss"
  ARGS ${R}/regression_sliver_split.json --max-iterations 20 --no-remesh --subdivisions 2
       -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json
  CHECK2 report @OUT@/report.json remeshed=false subdivisions=1 target_met=true)
cli_test(${cr} "usage: --subdivisions out of range" RC 2 ARGS ${R}/l_notched.json --subdivisions 9)
cli_test(${cr} "deterministic with the second run from a remeshing"
  ARGS ${R}/regression_sliver_split.json --max-iterations 20 REPEAT @STDOUT@)
cli_test(${cr} "--max-steiner 0 adds no vertex"
  ARGS ${R}/l_notched.json --max-steiner 0 -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 report @OUT@/report.json steiner_points=0)
cli_test(${cr} "--max-iterations 0 and --max-edge"
  ARGS ${R}/l_notched.json --max-iterations 0 --max-edge 0.5 -o @OUT@/mesh.json
  CHECK1 mesh @OUT@/mesh.json)
cli_test(${cr} "every output, --picture"
  ARGS ${R}/comb_star.json --min-angle 15 -o @OUT@/mesh.json --picture @OUT@/meshes.png
       --report @OUT@/report.json
  FILES @OUT@/mesh.json @OUT@/meshes.png @OUT@/report.json CHECK1 mesh @OUT@/mesh.json)
cli_test(${cr} "deterministic: identical bytes on a second run"
  ARGS ${R}/comb_star.json REPEAT @STDOUT@)
cli_test(${cr} "-v says the stop reason on stderr"
  ARGS ${R}/comb_star.json -v -o @OUT@/mesh.json
  STDERR any STDERR_REGEX "ct-refine: stopped: (target met|no operation improves|iteration limit|Steiner limit)")

# --- bad input: exit 3, one line naming the file, no output file
foreach(bad flipped_triangle index_out_of_range mismatched_counts not_a_disk malformed)
  cli_test(${cr} "bad mesh: ${bad}" RC 3 OUT_EMPTY
    ARGS ${R}/${bad}.json -o @OUT@/mesh.json --report @OUT@/report.json STDERR_REGEX "${bad}\\.json")
endforeach()
cli_test(${cr} "missing file" RC 3 OUT_EMPTY
  ARGS ${R}/no_such_mesh.json -o @OUT@/mesh.json STDERR_REGEX "no_such_mesh\\.json")
cli_test(${cr} "a polygon is not a mesh" RC 3 OUT_EMPTY
  ARGS @DATA@/polygons/square.json -o @OUT@/mesh.json STDERR_REGEX "square\\.json")

# --- usage errors: exit 2; unwritable outputs: exit 4
cli_test(${cr} "usage: --min-angle out of range" RC 2 ARGS ${R}/l_notched.json --min-angle 75)
cli_test(${cr} "usage: --max-steiner negative" RC 2 ARGS ${R}/l_notched.json --max-steiner -1)
cli_test(${cr} "usage: unknown option" RC 2 ARGS ${R}/l_notched.json --frobnicate)
cli_test(${cr} "unwritable --report leaves no mesh" RC 4 OUT_EMPTY
  ARGS ${R}/l_notched.json -o @OUT@/mesh.json --report /nonexistent-dir/r.json
  STDERR_REGEX "/nonexistent-dir/r\\.json")
