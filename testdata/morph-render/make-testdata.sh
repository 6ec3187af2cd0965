#!/bin/sh
# Regenerates testdata/morph-render/ (run from the repository root after building:
# testdata/morph-render/make-testdata.sh [BUILD_DIR]):
#   human_airplane_frames.json  5 frames of arap-interp on testdata/arap-interp/human_airplane_png.json
#                               (the bundled 128 x 128 silhouettes), with rotations
#   source_64.png, target_64.png  64 x 64 RGB textures (a gradient with a grid of dots and a
#                               checker), to be mapped onto the 128 x 128 frame with --image-frame
set -eu
build=${1:-build}
here=testdata/morph-render
"$build/bin/arap-interp" testdata/arap-interp/human_airplane_png.json --frames 5 \
  -o "$here/human_airplane_frames.json"
python3 - "$here" <<'PY'
import struct, sys, zlib
def png(path, w, h, pixel):
    raw = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(w)) for y in range(h))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
out = sys.argv[1]
png(f"{out}/source_64.png", 64, 64,
    lambda x, y: (30, 30, 30) if x % 8 == 4 and y % 8 == 4 else (60 + 3 * x, 60 + 3 * y, 200))
png(f"{out}/target_64.png", 64, 64,
    lambda x, y: (230, 120, 40) if (x // 8 + y // 8) % 2 else (250, 230, 180))
PY
