#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates docs/warp-comparison.png: the bundled human -> airplane textures morphed three ways,
# one row each (t = 0, 0.25, 0.5, 0.75, 1): rigid interpolation of a compatible mesh
# (ct-triangulate | ct-refine | arap-interp | morph-render), line segments (morph-render --warp
# beier-neely) and MLS rigid (--warp mls-rigid), with the hand-placed controls of testdata/warp/.
# Each row is labelled with its method by morph-render --sheet-title.
# Usage: scripts/warp-comparison.sh [OUT.png]   (default docs/warp-comparison.png)
# Needs the tools built in ${MORPHKIT_BUILD_DIR:-build}/bin; python3 (standard library) stacks rows.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/warp-comparison.png}
b="${MORPHKIT_BUILD_DIR:-build}/bin"
s=testdata/silhouettes
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pair=(--source-image "$s/human_texture.png" --target-image "$s/airplane_texture.png")
sheet=(--sheet-frames 5 --sheet-columns 5 --sheet-cell 128 --background white)

"$b/ct-triangulate" "$s/human.png" "$s/airplane.png" --vertices 64 -o "$tmp/mesh.json"
"$b/ct-refine" "$tmp/mesh.json" -o "$tmp/refined.json"
"$b/arap-interp" "$tmp/refined.json" --frames 9 -o "$tmp/frames.json"
"$b/morph-render" "$tmp/frames.json" "${pair[@]}" --image-frame 128x128 --view image \
  --size 128x128 "${sheet[@]}" --sheet-title "rigid interpolation (arap-interp)" \
  --sheet "$tmp/1_rigid.png"
"$b/morph-render" --warp beier-neely --lines testdata/warp/human_airplane_lines.json "${pair[@]}" \
  --frames 9 "${sheet[@]}" --sheet-title "line segments (Beier-Neely)" --sheet "$tmp/2_lines.png"
"$b/morph-render" --warp mls-rigid --points testdata/warp/human_airplane_points.json "${pair[@]}" \
  --frames 9 "${sheet[@]}" --sheet-title "MLS rigid" --sheet "$tmp/3_mls.png"

python3 - "$out" "$tmp/1_rigid.png" "$tmp/2_lines.png" "$tmp/3_mls.png" <<'PY'
"""Stacks same-width 8-bit RGB/RGBA PNGs top to bottom into one RGB PNG (standard library)."""
import struct, sys, zlib

def read_png(path):
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, path
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, prev = zlib.decompress(idat), [], bytearray(w * bpp)
    stride = w * bpp
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            c = prev[i - bpp] if i >= bpp else 0
            up = prev[i]
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + up) & 255
            elif f == 3: line[i] = (line[i] + (a + up) // 2) & 255
            elif f == 4:
                p = a + up - c
                pa, pb, pc = abs(p - a), abs(p - up), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else up if pb <= pc else c)) & 255
        prev = line
        rgb = bytearray()
        for x in range(w):
            px = line[x * bpp:x * bpp + bpp]
            al = px[3] if bpp == 4 else 255
            rgb += bytes((v * al + 255 * (255 - al) + 127) // 255 for v in px[:3])
        rows.append(bytes(rgb))
    return w, rows

out, paths = sys.argv[1], sys.argv[2:]
images = [read_png(p) for p in paths]
width = images[0][0]
assert all(w == width for w, _ in images), "rows of different widths"
rows = [r for _, rs in images for r in rs]
raw = b"".join(b"\0" + r for r in rows)
chunk = lambda k, d: struct.pack(">I", len(d)) + k + d + struct.pack(">I", zlib.crc32(k + d))
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, len(rows), 8, 2, 0, 0, 0))
       + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
tmp = out + ".tmp"
open(tmp, "wb").write(png)
import os
os.replace(tmp, out)
print(f"warp-comparison: wrote {out} ({width}x{len(rows)}, rows: rigid interpolation, "
      "line segments, MLS rigid)")
PY
