# CLI tests of morph-render --warp (docs/man/morph-render.md, WARPS), auto-included.
if(NOT TARGET morph-render)
  return()
endif()
set(W @DATA@/warp)
set(mr morph-render)
set(pair --source-image @DATA@/silhouettes/human_texture.png
         --target-image @DATA@/silhouettes/airplane_texture.png)

# --- valid inputs
foreach(method mls-affine mls-similar mls-rigid)
  cli_test(${mr} "--warp ${method}: frames, sheet and GIF"
    ARGS --warp ${method} --points ${W}/human_airplane_points.json ${pair} --frames 5
         -o @OUT@/f_%02d.png --sheet @OUT@/sheet.png --sheet-cell 64 --video @OUT@/m.gif
    FILES @OUT@/f_00.png @OUT@/f_04.png @OUT@/sheet.png @OUT@/m.gif)
endforeach()
cli_test(${mr} "--warp beier-neely: frames at --size, opaque background"
  ARGS --warp beier-neely --lines ${W}/human_airplane_lines.json ${pair} --frames 3
       --size 64x48 --background white --line-a 2 --line-b 1.5 --line-p 0.25 -o @OUT@/b_%d.png
  FILES @OUT@/b_0.png @OUT@/b_2.png)
cli_test(${mr} "--warp deterministic: identical bytes on a second run"
  ARGS --warp mls-rigid --points ${W}/human_airplane_points.json ${pair} --frames 4 -j 2
       --grid-step 4 -o @OUT@/f_%d.png --sheet @OUT@/s.png
  REPEAT @OUT@/f_0.png @OUT@/f_3.png @OUT@/s.png)

# --- bad input: exit 3, one line naming the file, nothing written
cli_test(${mr} "--warp: a segment of zero length" RC 3
  ARGS --warp beier-neely --lines ${W}/bad_zero_segment.json ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "bad_zero_segment.json: source segment 0 has zero length" OUT_EMPTY)
cli_test(${mr} "--warp mls-affine: fewer than 3 points" RC 3
  ARGS --warp mls-affine --points ${W}/bad_two_points.json ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "bad_two_points.json: control points: 2 given.*at least 3" OUT_EMPTY)
cli_test(${mr} "--warp: mismatched point counts" RC 3
  ARGS --warp mls-rigid --points ${W}/bad_mismatched.json ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "bad_mismatched.json: .*counts must match" OUT_EMPTY)
cli_test(${mr} "--warp: malformed controls JSON" RC 3
  ARGS --warp mls-rigid --points @DATA@/arap-interp/bad_malformed.json ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "bad_malformed.json" OUT_EMPTY)

# --- usage: exit 2
cli_test(${mr} "--warp without --points" RC 2 ARGS --warp mls-rigid ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "needs --points" OUT_EMPTY)
cli_test(${mr} "--warp without images" RC 2
  ARGS --warp beier-neely --lines ${W}/human_airplane_lines.json -o @OUT@/f_%d.png
  STDERR_REGEX "needs --source-image and --target-image" OUT_EMPTY)
cli_test(${mr} "--frames without --warp" RC 2
  ARGS @DATA@/morph-render/human_airplane_frames.json --frames 3 -o @OUT@/f_%d.png
  STDERR_REGEX "only with --warp" OUT_EMPTY)
cli_test(${mr} "--warp with a FRAMES file" RC 2
  ARGS @DATA@/morph-render/human_airplane_frames.json --warp mls-rigid
       --points ${W}/human_airplane_points.json ${pair} -o @OUT@/f_%d.png
  STDERR_REGEX "FRAMES: not with --warp" OUT_EMPTY)
cli_test(${mr} "help lists the warp options" ARGS --help
  STDOUT_REGEX "--warp.*--lines.*--points.*--frames.*--line-a.*--mls-alpha.*--grid-step")
