# CLI tests of ct-triangulate (docs/man/ct-triangulate.md), included by tests/cli/CMakeLists.txt.
set(P @DATA@/polygons)
set(B @DATA@/ct-triangulate)
set(S @DATA@/silhouettes)
set(ct ct-triangulate)

# --- help and version
cli_test(${ct} "help prints usage on stdout" ARGS --help STDOUT_REGEX "SOURCE.*TARGET.*--vertices")
cli_test(${ct} "version" ARGS --version STDOUT_REGEX "^ct-triangulate \\(morphkit\\) 0\\.1\\.0\n$")

# --- valid inputs
cli_test(${ct} "square vs square-ish, identity"
  ARGS ${P}/square.json ${P}/quad.json -o @OUT@/mesh.json STDOUT empty
  CHECK1 mesh @OUT@/mesh.json --input-vertices 4 --source ${P}/square.json --target ${P}/quad.json)
cli_test(${ct} "mesh goes to stdout by default"
  ARGS ${P}/square.json ${P}/quad.json STDOUT nonempty
  CHECK1 mesh @STDOUT@ --input-vertices 4)
cli_test(${ct} "source from stdin" STDIN ${P}/square.json
  ARGS - ${P}/quad.json -o @OUT@/mesh.json
  CHECK1 mesh @OUT@/mesh.json --source ${P}/square.json --target ${P}/quad.json)
cli_test(${ct} "clockwise input"
  ARGS ${P}/square_cw.json ${P}/quad_cw.json -o @OUT@/mesh.json
  CHECK1 mesh @OUT@/mesh.json --source ${P}/square_cw.json --target ${P}/quad_cw.json)
cli_test(${ct} "non-convex pair, reflex vertices apart"
  ARGS ${P}/l_shape.json ${P}/notched.json -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 6 --source ${P}/l_shape.json
  CHECK2 report @OUT@/report.json "correspondence.method=\"identity\"" vertices !valid)
cli_test(${ct} "comb vs star, with --check"
  ARGS ${P}/comb.json ${P}/star.json --check -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 12 --source ${P}/comb.json --target ${P}/star.json
  CHECK2 report @OUT@/report.json tool=\"ct-triangulate\" vertices steiner_points triangles
         source.min_angle source.pct_le_10 source.pct_le_15 source.pct_le_20 target.min_angle
         target.pct_le_10 target.pct_le_15 target.pct_le_20 mean_edge_deformation
         stats.common_diagonal_splits stats.link_path_splits stats.leaves stats.optimal_leaves stats.overlay_leaves stats.link_path_steiner
         stats.interior_steiner seconds)
cli_test(${ct} "unequal counts are matched by features by default"
  ARGS ${P}/square.json ${P}/hexagon.json -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 6
  CHECK2 report @OUT@/report.json "correspondence.method=\"features\"" correspondence.vertices=6)
cli_test(${ct} "--vertices resamples equal counts"
  ARGS ${P}/comb.json ${P}/star.json --vertices 30 -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 30
  CHECK2 report @OUT@/report.json "correspondence.method=\"features\"")
cli_test(${ct} "--match arclength: equal arc-length steps and the best shift"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 40 --match arclength -o @OUT@/mesh.json
       --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 40
  CHECK2 report @OUT@/report.json "correspondence.method=\"automatic\"" correspondence.target_shift)
cli_test(${ct} "--match features: shape-aware alignment"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 40 --match features -o @OUT@/mesh.json
       --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 40
  CHECK2 report @OUT@/report.json "correspondence.method=\"features\"" correspondence.vertices=40)
cli_test(${ct} "--match arclength on unequal polygon counts"
  ARGS ${P}/comb.json ${P}/hexagon.json --match arclength -o @OUT@/mesh.json
       --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 12
  CHECK2 report @OUT@/report.json "correspondence.method=\"automatic\"")
cli_test(${ct} "anchors"
  ARGS ${P}/square.json ${P}/hexagon.json --anchors ${B}/anchors_square_hexagon.json --vertices 12
       -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --input-vertices 12
  CHECK2 report @OUT@/report.json "correspondence.method=\"anchors\"")
cli_test(${ct} "silhouette images (PGM)"
  ARGS ${S}/blob.pgm ${S}/cross.pgm -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json
  CHECK2 report @OUT@/report.json triangles)
cli_test(${ct} "silhouette images (PNG) with every output"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 64 -o @OUT@/mesh.json --obj @OUT@/m
       --report @OUT@/report.json --picture @OUT@/meshes.png
  FILES @OUT@/mesh.json @OUT@/m_source.obj @OUT@/m_target.obj @OUT@/report.json @OUT@/meshes.png
  CHECK1 mesh @OUT@/mesh.json --input-vertices 64
  CHECK2 obj @OUT@/m_source.obj --mesh @OUT@/mesh.json --side source --flip-y
  CHECK3 obj @OUT@/m_target.obj --mesh @OUT@/mesh.json --side target --flip-y
  CHECK4 report @OUT@/report.json correspondence.vertices=64)
cli_test(${ct} "--pixel-frame: OBJ files keep the silhouettes' y-down pixels"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 64 -o @OUT@/mesh.json --obj @OUT@/m
       --pixel-frame
  CHECK1 obj @OUT@/m_source.obj --mesh @OUT@/mesh.json --side source
  CHECK2 obj @OUT@/m_target.obj --mesh @OUT@/mesh.json --side target)
cli_test(${ct} "--obj with textures: y up, vt and mtllib agree with v and f, per side"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 64 -o @OUT@/mesh.json --obj @OUT@/m
       --source-image ${S}/human_texture.png --target-image ${S}/airplane_texture.png
  FILES @OUT@/m_source.mtl @OUT@/m_target.mtl
  CHECK1 obj @OUT@/m_source.obj --mesh @OUT@/mesh.json --side source --flip-y --uv-frame 128x128
         --mtllib m_source.mtl
  CHECK2 obj @OUT@/m_target.obj --mesh @OUT@/mesh.json --side target --flip-y --uv-frame 128x128
         --uv-side target --mtllib m_target.mtl)
cli_test(${ct} "a texture that does not cover the mesh: exit 3, nothing written" RC 3 OUT_EMPTY
  ARGS ${S}/human.png ${S}/airplane.png --vertices 64 -o @OUT@/mesh.json --obj @OUT@/m
       --picture @OUT@/p.png --target-image ${S}/airplane_texture.png --image-frame 64x64
  STDERR_REGEX "airplane_texture\\.png: 128x128 image does not cover the mesh")
cli_test(${ct} "usage: a texture without --obj" RC 2
  ARGS ${S}/human.png ${S}/airplane.png --source-image ${S}/human_texture.png
  STDERR_REGEX "needs --obj")
cli_test(${ct} "--obj PREFIX ending in / names the files source.obj and target.obj"
  ARGS ${P}/square.json ${P}/quad.json -o @OUT@/mesh.json --obj @OUT@/
  FILES @OUT@/source.obj @OUT@/target.obj
  CHECK1 obj @OUT@/target.obj --mesh @OUT@/mesh.json --side target)
cli_test(${ct} "deterministic: identical bytes on a second run"
  ARGS ${P}/comb.json ${P}/hexagon.json --vertices 20 --obj @OUT@/m
  REPEAT @STDOUT@ @OUT@/m_source.obj @OUT@/m_target.obj)
cli_test(${ct} "deterministic: images"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 48 -o @OUT@/mesh.json
  REPEAT @OUT@/mesh.json)
cli_test(${ct} "deterministic: --match features"
  ARGS ${S}/human.png ${S}/airplane.png --vertices 48 --match features -o @OUT@/mesh.json
  REPEAT @OUT@/mesh.json)
cli_test(${ct} "-v explains on stderr, not stdout"
  ARGS ${P}/square.json ${P}/hexagon.json -v -o @OUT@/mesh.json
  STDERR any STDERR_REGEX "ct-triangulate: .*features" STDOUT empty)

# --- bad input: exit 3, one line naming the file, no output file
foreach(bad two_vertices bowtie repeated_vertex zero_area malformed wrong_type)
  cli_test(${ct} "bad source: ${bad}" RC 3 OUT_EMPTY
    ARGS ${B}/${bad}.json ${P}/quad.json -o @OUT@/mesh.json --report @OUT@/report.json
    STDERR_REGEX "${bad}\\.json")
endforeach()
cli_test(${ct} "bad target: bowtie" RC 3 OUT_EMPTY
  ARGS ${P}/square.json ${B}/bowtie.json -o @OUT@/mesh.json STDERR_REGEX "bowtie\\.json")
cli_test(${ct} "missing file" RC 3 OUT_EMPTY
  ARGS ${P}/square.json ${P}/no_such_file.json -o @OUT@/mesh.json STDERR_REGEX "no_such_file\\.json")
cli_test(${ct} "missing anchors file" RC 3 OUT_EMPTY
  ARGS ${P}/square.json ${P}/quad.json --anchors ${B}/no_such_anchors.json -o @OUT@/mesh.json
  STDERR_REGEX "no_such_anchors\\.json")
foreach(bad out_of_range out_of_order malformed)
  cli_test(${ct} "anchors ${bad}" RC 3 OUT_EMPTY
    ARGS ${P}/square.json ${P}/quad.json --anchors ${B}/anchors_${bad}.json -o @OUT@/mesh.json
    STDERR_REGEX "anchors_${bad}\\.json")
endforeach()
foreach(bad empty.png not_an_image.png black.pgm)
  cli_test(${ct} "bad image: ${bad}" RC 3 OUT_EMPTY
    ARGS ${B}/${bad} ${S}/cross.pgm -o @OUT@/mesh.json STDERR_REGEX "${bad}")
endforeach()
cli_test(${ct} "opposite orientations without resampling" RC 3 OUT_EMPTY
  ARGS ${P}/square.json ${P}/quad_cw.json -o @OUT@/mesh.json STDERR_REGEX "quad_cw\\.json.*hint")

# --- usage errors: exit 2
cli_test(${ct} "usage: no arguments" RC 2 STDERR_REGEX "hint: see 'ct-triangulate --help'")
cli_test(${ct} "usage: unknown option" RC 2 ARGS ${P}/square.json ${P}/quad.json --frobnicate)
cli_test(${ct} "usage: both inputs from stdin" RC 2 ARGS - -)
cli_test(${ct} "usage: --vertices below 3" RC 2 ARGS ${P}/square.json ${P}/quad.json --vertices 2)
cli_test(${ct} "usage: --threshold out of range" RC 2
  ARGS ${S}/blob.pgm ${S}/cross.pgm --threshold 300)
cli_test(${ct} "usage: unknown --match method" RC 2
  ARGS ${P}/square.json ${P}/hexagon.json --match nearest STDERR_REGEX "--match")
cli_test(${ct} "usage: --vertices not a number" RC 2
  ARGS ${P}/square.json ${P}/quad.json --vertices many)

# --- outputs that cannot be written: exit 4, and nothing else written
cli_test(${ct} "unwritable -o" RC 4
  ARGS ${P}/square.json ${P}/quad.json -o /nonexistent-dir/x.json STDERR_REGEX "/nonexistent-dir/x\\.json")
cli_test(${ct} "unwritable --report leaves no mesh" RC 4 OUT_EMPTY
  ARGS ${P}/square.json ${P}/quad.json -o @OUT@/mesh.json --report /nonexistent-dir/r.json
  STDERR_REGEX "/nonexistent-dir/r\\.json")
cli_test(${ct} "unwritable --obj leaves no mesh" RC 4 OUT_EMPTY
  ARGS ${P}/square.json ${P}/quad.json -o @OUT@/mesh.json --obj /nonexistent-dir/m
  STDERR_REGEX "/nonexistent-dir/m_source\\.obj")
cli_test(${ct} "-o naming a folder is refused" RC 4
  ARGS ${P}/square.json ${P}/quad.json -o @OUT@ STDERR_REGEX "folder")
cli_test(${ct} "usage: anchors and source both from stdin" RC 2
  ARGS - ${P}/quad.json --anchors - STDERR_REGEX "stdin")

# --- shapes with holes (docs/formats.md, polygon JSON version 2; compatible mesh version 2)
cli_test(${ct} "holes: a frame against a ring, one hole each"
  ARGS ${P}/frame_hole.json ${P}/ring_hole.json --check -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/mesh.json --holes 1 --source ${P}/frame_hole.json
  CHECK2 report @OUT@/report.json holes=1 stats.straight_cuts stats.link_cuts stats.cut_steiner)
cli_test(${ct} "holes: two holes each, vertex counts differing"
  ARGS ${P}/two_holes_a.json ${P}/two_holes_b.json -o @OUT@/mesh.json --obj @OUT@/m
  FILES @OUT@/m_source.obj @OUT@/m_target.obj
  CHECK1 mesh @OUT@/mesh.json --holes 2
  CHECK2 obj @OUT@/m_source.obj --mesh @OUT@/mesh.json)
cli_test(${ct} "holes: -v prints which hole goes with which"
  ARGS ${P}/two_holes_a.json ${P}/two_holes_b.json -v -o @OUT@/mesh.json
  STDERR any STDERR_REGEX "holes: source hole 0 -> target hole 0 .*source hole 1 -> target hole 1")
cli_test(${ct} "holes: silhouettes keep their holes, specks named on stderr"
  ARGS ${S}/ring.png ${S}/frame.png -o @OUT@/mesh.json
  STDERR any
  STDERR_REGEX "warning: .*ring\\.png: ignored a part of 1\\.0 px\\^2 .*\n.*warning: .*ring\\.png: ignored a hole of 2\\.0 px\\^2"
  CHECK1 mesh @OUT@/mesh.json --holes 1)
cli_test(${ct} "holes: --min-area 0 keeps the speck part, so the counts differ" RC 3 OUT_EMPTY
  ARGS ${S}/ring.png ${S}/frame.png --min-area 0 -o @OUT@/mesh.json
  STDERR any STDERR_REGEX "error: .*ring\\.png has 2 parts but .*frame\\.png has 1 part")
cli_test(${ct} "holes: mismatched topology names both counts" RC 3 OUT_EMPTY
  ARGS ${P}/frame_hole.json ${P}/square.json -o @OUT@/mesh.json --report @OUT@/report.json
  STDERR_REGEX "frame_hole\\.json has 1 hole but .*square\\.json has 0 holes")
foreach(bad "hole_outside:hole 0 is outside the outer loop"
            "hole_crossing:hole 0 crosses the outer loop at"
            "hole_touching:hole 0 touches the outer loop at"
            "holes_crossing:holes 0 and 1 cross at")
  string(REPLACE ":" ";" parts "${bad}")
  list(GET parts 0 file)
  list(GET parts 1 message)
  cli_test(${ct} "holes: bad source: ${file}" RC 3 OUT_EMPTY
    ARGS ${B}/${file}.json ${P}/frame_hole.json -o @OUT@/mesh.json
    STDERR_REGEX "${file}\\.json: ${message}")
endforeach()

# --- shapes of several parts (polygon JSON version 3; compatible mesh version 4)
cli_test(${ct} "parts: a frame and a square against a disc and a ring, matched by hole count"
  ARGS ${P}/frame_and_square.json ${P}/disc_and_ring.json --check -v -o @OUT@/mesh.json
       --report @OUT@/report.json --obj @OUT@/m
  STDERR any
  STDERR_REGEX "parts: source part 0 -> target part 1 .*parts: source part 1 -> target part 0"
  FILES @OUT@/m_source.obj @OUT@/m_target.obj
  CHECK1 mesh @OUT@/mesh.json --parts 2 --holes 1
  CHECK2 report @OUT@/report.json parts=2 holes=1)
cli_test(${ct} "parts: two squares against each other"
  ARGS ${P}/two_squares.json ${P}/two_squares.json -o @OUT@/mesh.json
  CHECK1 mesh @OUT@/mesh.json --parts 2 --holes 0 --input-vertices 8)
cli_test(${ct} "parts: silhouettes of two parts each keep both"
  ARGS ${S}/discs.png ${S}/blocks.png -o @OUT@/mesh.json --picture @OUT@/mesh.png
  FILES @OUT@/mesh.png
  CHECK1 mesh @OUT@/mesh.json --parts 2 --holes 1)
cli_test(${ct} "parts: mismatched part counts name both counts" RC 3 OUT_EMPTY
  ARGS ${S}/discs.png ${S}/frame.png -o @OUT@/mesh.json
  STDERR any STDERR_REGEX "error: .*discs\\.png has 2 parts but .*frame\\.png has 1 part")
cli_test(${ct} "parts: mismatched hole counts in matched parts name both counts" RC 3 OUT_EMPTY
  ARGS ${P}/frame_and_square.json ${P}/two_squares.json -o @OUT@/mesh.json
  STDERR_REGEX "frame_and_square\\.json part 0 has 1 hole but its match in .*two_squares\\.json, part [01], has 0 holes")
cli_test(${ct} "parts: --anchors with several parts is refused" RC 3 OUT_EMPTY
  ARGS ${P}/two_squares.json ${P}/two_squares.json --anchors ${B}/anchors_square_hexagon.json
       -o @OUT@/mesh.json
  STDERR_REGEX "anchors_square_hexagon\\.json: --anchors pin one outer loop; the shapes have 2 parts")
cli_test(${ct} "parts: overlapping parts are refused" RC 3 OUT_EMPTY
  ARGS ${B}/parts_overlapping.json ${P}/two_squares.json -o @OUT@/mesh.json
  STDERR_REGEX "parts_overlapping\\.json: parts 0 and 1 cross at")

# --- the tools after ct-triangulate on meshes with holes (issue 22): hole loops are boundaries
set(ring @DATA@/arap-interp/ring_frame_png.json)
cli_test(ct-refine "holes: ring to frame, every loop kept, the target met"
  ARGS ${ring} -o @OUT@/refined.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/refined.json --holes 1 --input-vertices 28
  CHECK2 report @OUT@/report.json target_met=true)
cli_test(ct-refine "holes: at 36 degrees the loops are split, holes included (16 splits)"
  ARGS ${ring} --min-angle 36 -o @OUT@/refined.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/refined.json --holes 1 --input-vertices 28
  CHECK2 report @OUT@/report.json target_met=true stats.boundary_splits=16)
cli_test(ct-refine "holes: --keep-boundary keeps every loop exactly"
  ARGS ${ring} --keep-boundary --min-angle 30 -o @OUT@/refined.json --report @OUT@/report.json
  CHECK1 mesh @OUT@/refined.json --holes 1 --input-vertices 28
  CHECK2 report @OUT@/report.json stats.boundary_splits=0)
# dart_hole_mesh.json: ct-triangulate testdata/polygons/dart_hole.json testdata/polygons/frame_hole.json
cli_test(ct-eval "holes: a hole corner counts in the corner limit"
  ARGS ${B}/dart_hole_mesh.json -o @OUT@/eval.json
  CHECK1 report @OUT@/eval.json source.corner_limit=73.73979529 target.corner_limit=90)
cli_test(ct-eval "holes: --modulus-bound is for simply-connected meshes" RC 3 OUT_EMPTY
  ARGS ${B}/mesh_with_hole.json --modulus-bound -o @OUT@/eval.json
  STDERR_REGEX "mesh_with_hole\\.json: modulus bound: simply-connected meshes only \\(this one has 1 hole\\)")
# --- keyframe sequences (issue 23): SOURCE TARGET MORE... gives one mesh valid in all K shapes
cli_test(${ct} "keyframes: three polygons, identity, version 3 with --check"
  ARGS ${P}/square.json ${P}/quad.json ${P}/square.json --check -o @OUT@/mesh.json
       --report @OUT@/report.json
  CHECK1 keyframes @OUT@/mesh.json --shapes 3 --input-vertices 4 --shape ${P}/square.json
         --shape ${P}/quad.json --shape ${P}/square.json
  CHECK2 report @OUT@/report.json shapes=3 "correspondence.method=\"identity\"" steiner_points
         min_angle shape_0.min_angle shape_2.min_angle stats.overlay_crossings seconds)
cli_test(${ct} "keyframes: a looped sequence of silhouettes, resampled"
  ARGS ${S}/human.png ${S}/airplane.png ${P}/star.json ${S}/human.png --vertices 40
       -o @OUT@/mesh.json --report @OUT@/report.json
  CHECK1 keyframes @OUT@/mesh.json --shapes 4 --input-vertices 40
  CHECK2 report @OUT@/report.json shapes=4 "correspondence.method=\"automatic\""
         correspondence.vertices=40)
cli_test(${ct} "keyframes: unequal polygon counts are resampled to the largest"
  ARGS ${P}/comb.json ${P}/hexagon.json ${P}/star.json -o @OUT@/mesh.json
  CHECK1 keyframes @OUT@/mesh.json --shapes 3 --input-vertices 12)
cli_test(${ct} "keyframes: two shapes read back as a keyframe mesh of 2"
  ARGS ${P}/comb.json ${P}/star.json -o @OUT@/mesh.json
  CHECK1 keyframes @OUT@/mesh.json --shapes 2 --input-vertices 12)
cli_test(${ct} "keyframes: fewer than two shapes is a usage error" RC 2
  ARGS ${P}/square.json STDERR_REGEX "TARGET")
cli_test(${ct} "keyframes: --obj needs two shapes" RC 2
  ARGS ${P}/square.json ${P}/quad.json ${P}/square.json --obj @OUT@/m
  STDERR_REGEX "--obj: needs exactly two shapes")
cli_test(${ct} "keyframes: a shape with holes is refused, naming it" RC 3 OUT_EMPTY
  ARGS ${P}/frame_hole.json ${P}/frame_hole.json ${P}/frame_hole.json -o @OUT@/mesh.json
  STDERR_REGEX "frame_hole\\.json: the shape has 1 hole")
cli_test(${ct} "keyframes: opposite orientation is refused, naming the file" RC 3 OUT_EMPTY
  ARGS ${P}/square.json ${P}/quad.json ${P}/square_cw.json -o @OUT@/mesh.json
  STDERR_REGEX "square_cw\\.json: its orientation is opposite")
cli_test(ct-refine "keyframes: refused, not supported yet" RC 3 OUT_EMPTY
  ARGS ${B}/keyframes_3.json -o @OUT@/refined.json
  STDERR_REGEX "keyframes_3\\.json: the mesh has 3 shapes: keyframe sequences are not supported by ct-refine yet")
cli_test(ct-eval "keyframes: refused, not supported yet" RC 3 OUT_EMPTY
  ARGS ${B}/keyframes_3.json -o @OUT@/eval.json
  STDERR_REGEX "keyframe sequences are not supported by ct-eval yet")
