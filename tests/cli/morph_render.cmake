# CLI tests of morph-render (docs/man/morph-render.md), included by tests/cli/CMakeLists.txt.
if(NOT TARGET morph-render)
  return()
endif()
set(R @DATA@/morph-render)
set(F ${R}/human_airplane_frames.json)
set(mr morph-render)
set(textures --source-image ${R}/source_64.png --target-image ${R}/target_64.png
             --image-frame 128x128)

# --- help and version
cli_test(${mr} "help prints usage on stdout" ARGS --help
  STDOUT_REGEX "FRAMES.*--output.*--sheet.*--video.*--source-image.*--color-by.*--view")
cli_test(${mr} "version" ARGS --version STDOUT_REGEX "^morph-render \\(morphkit\\) 0\\.1\\.0\n$")

# --- valid inputs
cli_test(${mr} "flat PNG sequence, one file per frame"
  ARGS ${F} -o @OUT@/frame_%04d.png --size 96x64
  FILES @OUT@/frame_0000.png @OUT@/frame_0004.png)
cli_test(${mr} "frames from stdin"
  STDIN ${F} ARGS - -o @OUT@/f_%d.png --size 32x32 FILES @OUT@/f_0.png @OUT@/f_4.png)
cli_test(${mr} "textured frames, contact sheet and GIF"
  ARGS ${F} ${textures} --view image --size 128x128 -o @OUT@/frame_%04d.png
       --sheet @OUT@/sheet.png --sheet-frames 5 --video @OUT@/morph.gif --fps 5
  FILES @OUT@/frame_0000.png @OUT@/frame_0004.png @OUT@/sheet.png @OUT@/morph.gif)
cli_test(${mr} "deterministic: identical bytes on a second run"
  ARGS ${F} ${textures} --size 100x80 --wireframe -j 2 -o @OUT@/frame_%04d.png
       --sheet @OUT@/sheet.png --video @OUT@/m.gif
  REPEAT @OUT@/frame_0000.png @OUT@/frame_0002.png @OUT@/frame_0004.png @OUT@/sheet.png
         @OUT@/m.gif)
foreach(what rotation distortion)
  cli_test(${mr} "--color-by ${what} with legend and wireframe"
    ARGS ${F} --color-by ${what} --wireframe --background white --sheet @OUT@/sheet.png
         -o @OUT@/f_%02d.png --size 200x200
    FILES @OUT@/sheet.png @OUT@/f_00.png @OUT@/f_04.png)
endforeach()
cli_test(${mr} "--view box and colours"
  ARGS ${F} --view 0,0,128,128 --size 64x64 --color "#336699" --background 10,20,30
       -o @OUT@/one_%d.png FILES @OUT@/one_0.png)
cli_test(${mr} "-v reports on stderr, not stdout"
  ARGS ${F} -v --sheet @OUT@/s.png STDERR any STDERR_REGEX "morph-render: wrote 5 frames"
  STDOUT empty)

# --- bad input: exit 3, one error line, nothing written
cli_test(${mr} "missing frames file" RC 3 ARGS @DATA@/morph-render/none.json -o @OUT@/f_%d.png
  STDERR_REGEX "none.json" OUT_EMPTY)
cli_test(${mr} "malformed frames JSON" RC 3 ARGS @DATA@/arap-interp/bad_malformed.json
  -o @OUT@/f_%d.png STDERR_REGEX "bad_malformed.json" OUT_EMPTY)
cli_test(${mr} "a compatible mesh is not a frames file" RC 3
  ARGS @DATA@/arap-interp/square_fan.json -o @OUT@/f_%d.png OUT_EMPTY)
cli_test(${mr} "missing image" RC 3 ARGS ${F} --source-image ${R}/none.png -o @OUT@/f_%d.png
  STDERR_REGEX "none.png" OUT_EMPTY)
cli_test(${mr} "unreadable image" RC 3 ARGS ${F} --source-image ${F} -o @OUT@/f_%d.png
  STDERR_REGEX "human_airplane_frames.json: cannot decode image" OUT_EMPTY)
cli_test(${mr} "image that does not cover the mesh" RC 3
  ARGS ${F} --source-image ${R}/source_64.png -o @OUT@/f_%d.png
  STDERR_REGEX "source_64.png: 64x64 image does not cover the mesh.*--image-frame" OUT_EMPTY)
cli_test(${mr} "--color-by depth without depth" RC 3 ARGS ${F} --color-by depth
  -o @OUT@/f_%d.png STDERR_REGEX "no per-triangle depth" OUT_EMPTY)

# --- outputs: exit 4, nothing that looks like a finished sequence
cli_test(${mr} "pattern without a frame number for several frames" RC 4
  ARGS ${F} -o @OUT@/frame.png STDERR_REGEX "no frame number" OUT_EMPTY)
cli_test(${mr} "sheet in a missing folder: frames rendered but not left behind" RC 4
  ARGS ${F} -o @OUT@/frame_%04d.png --sheet @OUT@/missing/dir/sheet.png OUT_EMPTY)
cli_test(${mr} "unknown video container" RC 4 ARGS ${F} --video @OUT@/m.xyz
  STDERR_REGEX "unknown video container" OUT_EMPTY)
find_program(MORPHKIT_FFMPEG ffmpeg)
if(NOT MORPHKIT_FFMPEG)
  cli_test(${mr} "mp4 without ffmpeg is refused clearly" RC 4 ARGS ${F} --video @OUT@/m.mp4
    -o @OUT@/f_%d.png STDERR_REGEX "no video encoder for .mp4.*ffmpeg is not installed" OUT_EMPTY)
else()
  cli_test(${mr} "mp4 through ffmpeg" ARGS ${F} --video @OUT@/m.mp4 --size 64x48 FILES @OUT@/m.mp4)
endif()

# --- usage: exit 2
cli_test(${mr} "no output asked for" RC 2 ARGS ${F} STDERR_REGEX "at least one output")
cli_test(${mr} "bad --size" RC 2 ARGS ${F} --size 12 --sheet @OUT@/s.png)
cli_test(${mr} "bad colour" RC 2 ARGS ${F} --background pink --sheet @OUT@/s.png)
cli_test(${mr} "textures with --color-by" RC 2 ARGS ${F} ${textures} --color-by rotation
  --sheet @OUT@/s.png)

# --- the whole pipeline: ct-triangulate | ct-refine | arap-interp | morph-render
if(TARGET ct-triangulate AND TARGET ct-refine AND TARGET arap-interp)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${mr}/pipeline)
  set(s ${PROJECT_SOURCE_DIR}/testdata/silhouettes)
  set(t ${PROJECT_SOURCE_DIR}/testdata/morph-render)
  add_test(NAME "cli: ${mr}: pipeline ct-triangulate | ct-refine | arap-interp | morph-render"
    COMMAND sh -c "set -e; rm -rf '${work}'; mkdir -p '${work}'; \
'${cli_bin}/ct-triangulate' '${s}/human.png' '${s}/airplane.png' --vertices 48 \
| '${cli_bin}/ct-refine' - --min-angle 20 | '${cli_bin}/arap-interp' - --frames 6 \
| '${cli_bin}/morph-render' - --source-image '${t}/source_64.png' \
  --target-image '${t}/target_64.png' --image-frame 128x128 --view image --size 128x128 \
  -o '${work}/frame_%04d.png' --sheet '${work}/sheet.png' --video '${work}/m.gif'; \
test -s '${work}/frame_0005.png' && test -s '${work}/sheet.png' && test -s '${work}/m.gif'")
  set_tests_properties("cli: ${mr}: pipeline ct-triangulate | ct-refine | arap-interp | morph-render"
    PROPERTIES LABELS "cli;${mr}")
endif()

# --- a ring to a square frame (one hole each, issue 22): the hole stays transparent in every
#     frame, the ring's body does not (pixels of the 64 x 64 silhouettes, y down)
if(TARGET arap-interp)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${mr}/holes)
  set(ring ${PROJECT_SOURCE_DIR}/testdata/arap-interp/ring_frame_png.json)
  set(name "cli: ${mr}: holes: a pixel inside the hole stays background in every frame")
  add_test(NAME "${name}"
    COMMAND sh -c "set -e; rm -rf '${work}'; mkdir -p '${work}'; \
'${cli_bin}/arap-interp' '${ring}' --frames 3 \
| '${cli_bin}/morph-render' - --view 0,0,64,64 --size 64x64 -o '${work}/f_%d.png'; \
for f in 0 1 2; do '$<TARGET_FILE:cli-check>' png '${work}'/f_$f.png \
  --pixel 32,32=0,0,0,0 --pixel 1,1=0,0,0,0 --pixel-not 12,32=0,0,0,0; done")
  set_tests_properties("${name}" PROPERTIES LABELS "cli;${mr}")
endif()

# --- two parts each (issue 22): the ring's hole and the gap between the parts stay background,
#     both parts are drawn in every frame
if(TARGET arap-interp)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${mr}/parts)
  set(parts ${PROJECT_SOURCE_DIR}/testdata/arap-interp/discs_blocks_png.json)
  set(name "cli: ${mr}: parts: both parts drawn, hole and gap background in every frame")
  add_test(NAME "${name}"
    COMMAND sh -c "set -e; rm -rf '${work}'; mkdir -p '${work}'; \
'${cli_bin}/arap-interp' '${parts}' --frames 3 \
| '${cli_bin}/morph-render' - --view 0,0,64,64 --size 64x64 -o '${work}/f_%d.png'; \
for f in 0 1 2; do '$<TARGET_FILE:cli-check>' png '${work}'/f_$f.png \
  --pixel 18,30=0,0,0,0 --pixel 34,8=0,0,0,0 --pixel-not 48,32=0,0,0,0 \
  --pixel-not 8,30=0,0,0,0; done")
  set_tests_properties("${name}" PROPERTIES LABELS "cli;${mr}")
endif()

# --- --sheet-title and --color-by part
cli_test(${mr} "contact sheet with a title"
  ARGS ${F} --size 64x64 --sheet @OUT@/sheet.png --sheet-title "rigid interpolation"
  FILES @OUT@/sheet.png)
cli_test(${mr} "--color-by part needs a posed morph" RC 3 OUT_EMPTY
  ARGS ${F} --color-by part --sheet @OUT@/sheet.png STDERR_REGEX "no body parts")
