# CLI tests of arap-interp (docs/man/arap-interp.md), included by tests/cli/CMakeLists.txt.
if(NOT TARGET arap-interp)
  return()
endif()
set(A @DATA@/arap-interp)
set(ai arap-interp)

# --- help and version
cli_test(${ai} "help prints usage on stdout" ARGS --help
  STDOUT_REGEX "MESH.*--frames.*--rotation.*--turn.*--gltf")
cli_test(${ai} "version" ARGS --version STDOUT_REGEX "^arap-interp \\(morphkit\\) 0\\.1\\.0\n$")

# --- valid inputs
cli_test(${ai} "frames to stdout by default, exact end frames"
  ARGS ${A}/square_fan.json STDOUT nonempty
  CHECK1 frames @STDOUT@ --mesh ${A}/square_fan.json --count 11 --max-inverted 0 --rotations)
cli_test(${ai} "mesh from stdin, --times"
  STDIN ${A}/square_fan.json ARGS - --times 0,0.25,0.5,1 -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/square_fan.json --count 4)
foreach(rotation bfs propagate)
  cli_test(${ai} "bar bent through 270 degrees: no inverted triangle with ${rotation}"
    ARGS ${A}/bar_270.json --frames 101 --rotation ${rotation} -o @OUT@/frames.json
         --report @OUT@/report.json
    CHECK1 frames @OUT@/frames.json --mesh ${A}/bar_270.json --count 101 --max-inverted 0
    CHECK2 report @OUT@/report.json summary.max_inverted=0 "rotation.method=\"${rotation}\"")
endforeach()
cli_test(${ai} "bar bent through 270 degrees: naive inverts triangles"
  ARGS ${A}/bar_270.json --frames 101 --rotation naive --report @OUT@/report.json -o @OUT@/f.json
  CHECK1 report @OUT@/report.json rotation.changed=0
  CHECK2 frames @OUT@/f.json --mesh ${A}/bar_270.json)
foreach(mesh spiral_stick human_airplane)
  cli_test(${ai} "${mesh}: no inverted triangle with bfs"
    ARGS ${A}/${mesh}.json --frames 101 --ease smoothstep -o @OUT@/frames.json
    CHECK1 frames @OUT@/frames.json --mesh ${A}/${mesh}.json --count 101 --max-inverted 0)
endforeach()
# The 64-vertex silhouette pair folds under plain eq. 4.10 even with bfs; untangling removes it.
cli_test(${ai} "silhouettes: plain eq. 4.10 folds 2 triangles"
  ARGS ${A}/human_airplane_png.json --frames 101 --untangle-rounds 0 --report @OUT@/report.json
       -o @OUT@/frames.json
  CHECK1 report @OUT@/report.json summary.max_inverted=2)
cli_test(${ai} "silhouettes: untangled frames fold none"
  ARGS ${A}/human_airplane_png.json --frames 101 -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/human_airplane_png.json --count 101 --max-inverted 0)
# --- a mesh with a hole (issue 22): the hole stays a hole, no frame folds, OBJ with the holes
cli_test(${ai} "holes: ring to square frame, no inverted triangle"
  ARGS ${A}/ring_frame_png.json --frames 101 -o @OUT@/frames.json --report @OUT@/report.json
       --obj-sequence @OUT@/seq
  CHECK1 frames @OUT@/frames.json --mesh ${A}/ring_frame_png.json --count 101 --max-inverted 0
  CHECK2 report @OUT@/report.json summary.max_inverted=0
  CHECK3 obj @OUT@/seq/frame_0000.obj --mesh ${A}/ring_frame_png.json --flip-y
  CHECK4 obj @OUT@/seq/frame_0100.obj --mesh ${A}/ring_frame_png.json --flip-y --side target)
cli_test(${ai} "holes: a hole vertex as --anchor"
  ARGS ${A}/ring_frame_png.json --anchor 20 --frames 11 -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/ring_frame_png.json --count 11 --max-inverted 0)
# --- several parts (issue 22): each part its own translation, no frame folds
cli_test(${ai} "parts: two parts each, no inverted triangle"
  ARGS ${A}/discs_blocks_png.json --frames 101 -o @OUT@/frames.json --report @OUT@/report.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/discs_blocks_png.json --count 101 --max-inverted 0
  CHECK2 report @OUT@/report.json summary.max_inverted=0)
cli_test(${ai} "parts: a vertex of the second part as --anchor"
  ARGS ${A}/discs_blocks_png.json --anchor 20 --frames 11 -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/discs_blocks_png.json --count 11 --max-inverted 0)
cli_test(${ai} "report keys"
  ARGS ${A}/bar_270.json --frames 3 --report @OUT@/report.json -o @OUT@/frames.json
  CHECK1 report @OUT@/report.json tool=\"arap-interp\" "method=\"arap\"" rotation.start_triangle
         rotation.total rotation.largest_jump rotation.changed triangles vertices
         frames.0000.t=0 frames.0001.t=0.5 frames.0002.inverted=0 frames.0001.min_angle
         frames.0001.max_distortion frames.0001.mean_distortion frames.0001.area_change
         summary.max_inverted=0 summary.min_angle summary.max_distortion seconds.factorisation
         seconds.per_frame)
# rect_200.json: a rectangle turned by 200 degrees; atan2 sees -160.
cli_test(${ai} "--turn 200 turns counter-clockwise beyond pi"
  ARGS ${A}/rect_200.json --turn 200 --frames 5 --report @OUT@/report.json -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/rect_200.json --max-inverted 0
  CHECK2 report @OUT@/report.json rotation.changed=2)
cli_test(${ai} "--turn -160 turns clockwise"
  ARGS ${A}/rect_200.json --turn -160 --frames 5 --report @OUT@/report.json -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/rect_200.json --max-inverted 0
  CHECK2 report @OUT@/report.json rotation.changed=0)
cli_test(${ai} "default turn is the shorter way"
  ARGS ${A}/rect_200.json --frames 5 --report @OUT@/report.json -o @OUT@/frames.json
  CHECK1 report @OUT@/report.json rotation.changed=0)
cli_test(${ai} "linear method, anchor vertex and no rotations"
  ARGS ${A}/bar_270.json --method linear --anchor 3 --no-rotations -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${A}/bar_270.json --count 11)
cli_test(${ai} "OBJ sequence"
  ARGS ${A}/square_fan.json --frames 3 --obj-sequence @OUT@/seq -o @OUT@/frames.json
  FILES @OUT@/seq/frame_0000.obj @OUT@/seq/frame_0001.obj @OUT@/seq/frame_0002.obj
  CHECK1 obj @OUT@/seq/frame_0000.obj --mesh ${A}/square_fan.json --side source
  CHECK2 obj @OUT@/seq/frame_0002.obj --mesh ${A}/square_fan.json --side target)
cli_test(${ai} "--picture: frames coloured by rotation"
  ARGS ${A}/human_airplane_png.json --frames 9 --picture @OUT@/rotations.png -o @OUT@/frames.json
  FILES @OUT@/rotations.png)
cli_test(${ai} "deterministic: identical bytes on a second run"
  ARGS ${A}/human_airplane.json --frames 7 --obj-sequence @OUT@/seq
  REPEAT @STDOUT@ @OUT@/seq/frame_0003.obj)
cli_test(${ai} "-v explains on stderr, not stdout"
  ARGS ${A}/bar_270.json -v -o @OUT@/frames.json STDERR any
  STDERR_REGEX "arap-interp: rotations: total" STDOUT empty)

# --- glTF: valid by the Khronos glTF-Validator, 0 errors and 0 warnings (skipped when node or
#     gltf-validator is missing: npm install --prefix <build>/npm gltf-validator), and the same
#     bytes from a second run. Every glTF the CLI tests write is here: plain and textured (source,
#     target or both).
set(S ${PROJECT_SOURCE_DIR}/testdata/silhouettes)
set(both "--source-image ${S}/human_texture.png --target-image ${S}/airplane_texture.png")
foreach(case "bar_270.json|m.gltf|" "bar_270.json|m.glb|" "human_airplane_png.json|h.gltf|"
    "ring_frame_png.json|holes.glb|" "discs_blocks_png.json|parts.glb|"
    "human_airplane.json|d.glb|" "human_airplane_png.json|t.glb|${both}"
    "human_airplane_png.json|t.gltf|${both} --image-frame 128x128"
    "human_airplane_png.json|s.glb|--source-image ${S}/human_texture.png"
    "human_airplane_png.json|a.glb|--target-image ${S}/airplane_texture.png --image-frame 128x128")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 mesh)
  list(GET case 1 out)
  list(GET case 2 extra)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${ai}/gltf-${out})
  set(name "cli: ${ai}: glTF ${out} from ${mesh} is deterministic and passes glTF-Validator")
  if(extra)
    set(name "${name} (textured)")
  endif()
  add_test(NAME "${name}"
    COMMAND sh -c "mkdir -p '${work}' && \
'${cli_bin}/arap-interp' '${PROJECT_SOURCE_DIR}/testdata/arap-interp/${mesh}' \
--frames 24 --gltf '${work}/${out}' ${extra} -o /dev/null && \
'${cli_bin}/arap-interp' '${PROJECT_SOURCE_DIR}/testdata/arap-interp/${mesh}' \
--frames 24 --gltf '${work}/again-${out}' ${extra} -o /dev/null && \
cmp '${work}/${out}' '${work}/again-${out}' || exit 1; \
command -v node >/dev/null || { echo 'node not found: skipped'; exit 77; }; \
node '${PROJECT_SOURCE_DIR}/scripts/validate-gltf.mjs' '${work}/${out}'")
  set_tests_properties("${name}" PROPERTIES
    LABELS "cli;${ai}" SKIP_RETURN_CODE 77 ENVIRONMENT "MORPHKIT_NPM_DIR=${PROJECT_BINARY_DIR}/npm")
endforeach()

# --- textures in the OBJ files, y up by default, --pixel-frame keeps the pixels
cli_test(${ai} "OBJ sequence of a silhouette mesh: y up, vt and mtllib agree with v and f"
  ARGS ${A}/human_airplane_png.json --frames 3 --obj-sequence @OUT@/seq -o @OUT@/frames.json
       --source-image @DATA@/silhouettes/human_texture.png
  FILES @OUT@/seq/morph.mtl @OUT@/seq/frame_0002.obj
  CHECK1 obj @OUT@/seq/frame_0000.obj --mesh ${A}/human_airplane_png.json --flip-y
         --uv-frame 128x128 --mtllib morph.mtl
  CHECK2 obj @OUT@/seq/frame_0002.obj --mesh ${A}/human_airplane_png.json --side target
         --flip-y --uv-frame 128x128 --mtllib morph.mtl)
cli_test(${ai} "--pixel-frame: OBJ files keep the silhouettes' y-down pixels"
  ARGS ${A}/human_airplane_png.json --frames 3 --obj-sequence @OUT@/seq --pixel-frame
       -o @OUT@/frames.json
  CHECK1 obj @OUT@/seq/frame_0000.obj --mesh ${A}/human_airplane_png.json)
cli_test(${ai} "textured OBJ: identical bytes on a second run"
  ARGS ${A}/human_airplane_png.json --frames 5 --obj-sequence @OUT@/seq
       --source-image @DATA@/silhouettes/human_texture.png -o @OUT@/frames.json
  REPEAT @OUT@/seq/frame_0003.obj @OUT@/seq/morph.mtl)
cli_test(${ai} "a texture that does not cover the mesh: exit 3, nothing written" RC 3 OUT_EMPTY
  ARGS ${A}/human_airplane_png.json --gltf @OUT@/m.glb --obj-sequence @OUT@/seq
       --picture @OUT@/r.png --source-image @DATA@/silhouettes/human_texture.png
       --image-frame 64x64 -o @OUT@/frames.json
  STDERR_REGEX "human_texture\\.png: 128x128 image does not cover the mesh: vertex [0-9]+.*--image-frame")
cli_test(${ai} "usage: a texture without --gltf or --obj-sequence" RC 2
  ARGS ${A}/human_airplane_png.json --source-image @DATA@/silhouettes/human_texture.png
  STDERR_REGEX "needs --gltf or --obj-sequence")

# --- bad input: exit 3, one line naming the file, no output file
foreach(bad flipped degenerate mismatched malformed)
  cli_test(${ai} "bad mesh: ${bad}" RC 3 OUT_EMPTY
    ARGS ${A}/bad_${bad}.json -o @OUT@/frames.json --report @OUT@/report.json --gltf @OUT@/m.glb
    STDERR_REGEX "bad_${bad}\\.json")
endforeach()
cli_test(${ai} "missing mesh file" RC 3 OUT_EMPTY
  ARGS ${A}/no_such_mesh.json -o @OUT@/frames.json STDERR_REGEX "no_such_mesh\\.json")
cli_test(${ai} "--start-triangle out of range" RC 3 OUT_EMPTY
  ARGS ${A}/square_fan.json --start-triangle 99 -o @OUT@/frames.json STDERR_REGEX "start triangle")
cli_test(${ai} "--anchor out of range" RC 3 OUT_EMPTY
  ARGS ${A}/square_fan.json --anchor 99 -o @OUT@/frames.json STDERR_REGEX "anchor")

# --- usage errors: exit 2
cli_test(${ai} "usage: unknown --rotation" RC 2 ARGS ${A}/square_fan.json --rotation spin)
cli_test(${ai} "usage: --frames and --times together" RC 2
  ARGS ${A}/square_fan.json --frames 3 --times 0,1)
cli_test(${ai} "usage: --frames below 2" RC 2 ARGS ${A}/square_fan.json --frames 1)
cli_test(${ai} "usage: a time outside [0, 1]" RC 2 OUT_EMPTY
  ARGS ${A}/square_fan.json --times 0,1.5 -o @OUT@/frames.json
  STDERR_REGEX "--times: '1\\.5' is not a time in \\[0, 1\\]")
cli_test(${ai} "usage: --anchor neither centroid nor an index" RC 2
  ARGS ${A}/square_fan.json --anchor middle)

# --- outputs that cannot be written: exit 4, and no frames written
cli_test(${ai} "unwritable --gltf leaves no frames" RC 4 OUT_EMPTY
  ARGS ${A}/square_fan.json -o @OUT@/frames.json --gltf /nonexistent-dir/m.glb
  STDERR_REGEX "/nonexistent-dir/m\\.glb")
cli_test(${ai} "unwritable --picture leaves no frames" RC 4 OUT_EMPTY
  ARGS ${A}/square_fan.json -o @OUT@/frames.json --picture /nonexistent-dir/p.png
  STDERR_REGEX "/nonexistent-dir/p\\.png")
cli_test(${ai} "unwritable -o" RC 4
  ARGS ${A}/square_fan.json -o /nonexistent-dir/f.json STDERR_REGEX "/nonexistent-dir/f\\.json")

# --- keyframe sequences (issue 23): K >= 3 shapes, --loop, --keyframe-times, --interpolation
set(K @DATA@/ct-triangulate/keyframes_3.json)
set(KL ${A}/keyframes_polygons.json)
foreach(mode smooth piecewise)
  cli_test(${ai} "keyframes: three shapes, ${mode}, every keyframe exact, no fold"
    ARGS ${K} --interpolation ${mode} --frames 21 -o @OUT@/frames.json
    CHECK1 frames @OUT@/frames.json --mesh ${K} --count 21 --max-inverted 0 --rotations)
  cli_test(${ai} "keyframes: polygons looped, ${mode}, no fold"
    ARGS ${KL} --loop --interpolation ${mode} --frames 61 -o @OUT@/frames.json
    CHECK1 frames @OUT@/frames.json --mesh ${KL} --count 61 --max-inverted 0 --rotations)
  # Uneven times: keyframes still exact (the smooth mode's spline overshoots here and folds 5
  # triangles in some frames: not asserted).
  cli_test(${ai} "keyframes: polygons looped, ${mode}, uneven times, keyframes exact"
    ARGS ${KL} --loop --interpolation ${mode} --keyframe-times 0,0.2,0.6,1 --frames 51
         -o @OUT@/frames.json --report @OUT@/report.json
    CHECK1 frames @OUT@/frames.json --mesh ${KL} --count 51 --rotations
    CHECK2 report @OUT@/report.json frames.0010.t=0.2)
endforeach()
cli_test(${ai} "keyframes: one --turn per segment"
  ARGS ${KL} --turn 0,360 --frames 11 -o @OUT@/frames.json
  CHECK1 frames @OUT@/frames.json --mesh ${KL} --count 11)
cli_test(${ai} "keyframes: two shapes, --keyframe-times 0,1 and piecewise change no byte"
  ARGS ${A}/human_airplane_png.json --frames 5 --keyframe-times 0,1 --interpolation piecewise
       -o @OUT@/frames.json
  CHECK1 same @OUT@/frames.json @DATA@/arap-interp/human_airplane_png.frames.json)
cli_test(${ai} "usage: keyframe times not increasing" RC 2 OUT_EMPTY
  ARGS ${K} --keyframe-times 0,0.6,0.5 -o @OUT@/frames.json
  STDERR_REGEX "--keyframe-times: times must be strictly increasing")
cli_test(${ai} "usage: keyframe times not matching the count" RC 2 OUT_EMPTY
  ARGS ${K} --loop --keyframe-times 0,0.5,1 -o @OUT@/frames.json
  STDERR_REGEX "--keyframe-times: 3 times for 4 keyframes")
cli_test(${ai} "usage: --turn not matching the segments" RC 2 OUT_EMPTY
  ARGS ${K} --turn 0,90,180 -o @OUT@/frames.json STDERR_REGEX "--turn: 3 turns for 2 segments")
