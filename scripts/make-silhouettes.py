#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Draws the project's own silhouettes into testdata/silhouettes/ (standard library only).

White shape on black, like the Kimia database: human.png and airplane.png (128x128, the demo pair),
blob.pgm and cross.pgm (32x32, plain-text PGM, used by the CLI tests), ring.png and frame.png
(64x64, shapes with one hole each, for the CLI tests of holes), discs.png and blocks.png (64x64,
two parts each, the left one with a hole, for the CLI tests of several parts). Also colour textures in the
same pixel frame as the demo pair, human_texture.png and airplane_texture.png (RGB, 128x128), which
morph-render maps onto the morph. With --batch DIR it writes instead the small silhouette folder
of the batch workflow test (workflow/Snakefile) into DIR: two humans, two airplanes, two empty
images, two shapes of two parts with holes and a pair differing in topology.
Re-running it rewrites the same bytes.
"""
import math
import os
import struct
import sys
import zlib


def capsule(x, y, ax, ay, bx, by, r):
    """True if (x, y) is within r of the segment (ax, ay)-(bx, by)."""
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
    return (x - ax - t * dx) ** 2 + (y - ay - t * dy) ** 2 <= r * r


def ellipse(x, y, cx, cy, rx, ry):
    return ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2 <= 1.0


def in_polygon(x, y, poly):
    inside = False
    for i in range(len(poly)):
        (ax, ay), (bx, by) = poly[i], poly[(i + 1) % len(poly)]
        if (ay > y) != (by > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            inside = not inside
    return inside


def human(x, y, hand_y=64, foot_dx=8):
    return (ellipse(x, y, 64, 18, 9, 10)                            # head
            or capsule(x, y, 64, 26, 64, 32, 4)                     # neck
            or ellipse(x, y, 64, 50, 13, 20)                        # torso
            or capsule(x, y, 54, 36, 34, hand_y, 4.5)               # left arm
            or capsule(x, y, 74, 36, 94, hand_y, 4.5)               # right arm
            or capsule(x, y, 58, 64, 58 - foot_dx, 116, 5.5)        # left leg
            or capsule(x, y, 70, 64, 70 + foot_dx, 116, 5.5))       # right leg


WING = [(58, 54), (70, 54), (120, 74), (120, 82), (70, 72), (58, 72), (8, 82), (8, 74)]
TAIL = [(60, 100), (68, 100), (90, 112), (90, 117), (68, 112), (60, 112), (38, 117), (38, 112)]


def airplane(x, y, sweep=0):
    wing = [(px, py + sweep * abs(px - 64) / 56) for px, py in WING]
    return (ellipse(x, y, 64, 64, 7, 56)
            or in_polygon(x, y, wing)
            or in_polygon(x, y, TAIL))


# The small folder of the batch workflow test (CLASS_INSTANCE stems, docs/batch.md): two poses of
# the human, two airplanes, and a class of two empty images that ct-triangulate must refuse.
BATCH = {
    "human_1": lambda x, y: human(x, y),
    "human_2": lambda x, y: human(x, y, hand_y=30, foot_dx=14),
    "airplane_1": lambda x, y: airplane(x, y),
    "airplane_2": lambda x, y: airplane(x, y, sweep=14),
    "empty_1": lambda x, y: False,
    "empty_2": lambda x, y: False,
    # shapes with holes and two parts each (discs and blocks at twice their size), and a class
    # whose two shapes differ in topology (a frame of one part against the two parts of discs)
    "parts_1": lambda x, y: discs(x / 2, y / 2),
    "parts_2": lambda x, y: blocks(x / 2, y / 2),
    "mixed_1": lambda x, y: frame(x / 2, y / 2),
    "mixed_2": lambda x, y: discs(x / 2, y / 2),
}


def blob(x, y):
    return ellipse(x, y, 15.5, 16.5, 11, 8) or ellipse(x, y, 20, 9, 5, 5)


def cross(x, y):
    return abs(x - 15.5) <= 4 and 3 <= y <= 28 or abs(y - 15.5) <= 4 and 3 <= x <= 28


def ring(x, y):
    """An annulus (one hole), a one-pixel speck of a hole in it and a 2x2 speck of a second part:
    the CLI tests check that the specks are ignored and named on stderr."""
    r2 = (x - 32) ** 2 + (y - 32) ** 2
    speck_hole = 31 < x < 32 and 50 < y < 51
    return (14 ** 2 <= r2 <= 27 ** 2 and not speck_hole) or (2 < x < 4 and 2 < y < 4)


def frame(x, y):
    """A square frame (one square hole), off-centre so that the two holes differ in place."""
    return 6 <= x <= 56 and 8 <= y <= 58 and not (26 <= x <= 44 and 22 <= y <= 40)


def discs(x, y):
    """Two parts: a ring (one hole) on the left, a solid disc on the right."""
    left = (x - 18) ** 2 + (y - 30) ** 2
    return 6 ** 2 <= left <= 13 ** 2 or (x - 48) ** 2 + (y - 34) ** 2 <= 11 ** 2


def blocks(x, y):
    """Two parts: a square frame (one square hole) on the left, a solid square on the right."""
    frame = 4 <= x <= 30 and 16 <= y <= 42 and not (12 <= x <= 22 and 24 <= y <= 34)
    return frame or (38 <= x <= 58 and 20 <= y <= 40)


def human_colour(x, y):
    """Skin-coloured head and hands, a striped red shirt, blue trousers; dark grey around."""
    if ellipse(x, y, 64, 18, 9, 10) or capsule(x, y, 64, 26, 64, 32, 4):
        eye = ellipse(x, y, 60.5, 16, 1.5, 1.5) or ellipse(x, y, 67.5, 16, 1.5, 1.5)
        return (40, 30, 30) if eye else (236, 188, 150)
    if y >= 64 and (capsule(x, y, 58, 64, 50, 116, 5.5) or capsule(x, y, 70, 64, 78, 116, 5.5)):
        return (40, 70, 150) if y < 108 else (50, 40, 35)
    if capsule(x, y, 54, 36, 34, 64, 4.5) or capsule(x, y, 74, 36, 94, 64, 4.5):
        if y > 58:
            return (236, 188, 150)
    stripe = int(y) // 4 % 2
    return (200, 40, 50) if stripe else (240, 200, 60)


def airplane_colour(x, y):
    """A silver fuselage with blue windows along it, red wing tips and a red-striped tail."""
    if in_polygon(x, y, WING) and not ellipse(x, y, 64, 64, 7, 56):
        return (210, 40, 40) if x < 24 or x > 104 else (170, 175, 185)
    if in_polygon(x, y, TAIL) and not ellipse(x, y, 64, 64, 7, 56):
        return (210, 40, 40) if int(x) // 4 % 2 else (235, 235, 240)
    if abs(x - 64) < 1.6 and 16 < y < 100 and int(y) % 6 < 3:
        return (40, 90, 200)
    return (40, 60, 110) if y < 18 else (200, 205, 215)


def raster(shape, size):
    """8-bit rows; a pixel is white when its centre is inside the shape."""
    return [bytes(255 if shape(x + 0.5, y + 0.5) else 0 for x in range(size)) for y in range(size)]


def colour_raster(colour, size):
    """RGB rows of colour(x, y) at every pixel centre (the texture covers the whole frame)."""
    return [bytes(c for x in range(size) for c in colour(x + 0.5, y + 0.5)) for y in range(size)]


def write_png(path, rows, colour_type=0):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
    height, width = len(rows), len(rows[0]) // (3 if colour_type == 2 else 1)
    raw = b"".join(b"\x00" + row for row in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def write_plain_pgm(path, rows):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write(f"P2\n# morphkit test silhouette, made by scripts/make-silhouettes.py\n")
        f.write(f"{len(rows[0])} {len(rows)}\n255\n")
        for row in rows:
            f.write(" ".join(str(v) for v in row) + "\n")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--batch":
        os.makedirs(sys.argv[2], exist_ok=True)
        for stem, shape in BATCH.items():
            write_png(os.path.join(sys.argv[2], stem + ".png"), raster(shape, 128))
        return 0
    if len(sys.argv) != 1:
        print("usage: make-silhouettes.py [--batch DIR]", file=sys.stderr)
        return 2
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    out = os.path.join(root, "testdata", "silhouettes")
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "human.png"), raster(human, 128))
    write_png(os.path.join(out, "airplane.png"), raster(airplane, 128))
    write_png(os.path.join(out, "human_texture.png"), colour_raster(human_colour, 128), 2)
    write_png(os.path.join(out, "airplane_texture.png"), colour_raster(airplane_colour, 128), 2)
    write_png(os.path.join(out, "ring.png"), raster(ring, 64))
    write_png(os.path.join(out, "frame.png"), raster(frame, 64))
    write_png(os.path.join(out, "discs.png"), raster(discs, 64))
    write_png(os.path.join(out, "blocks.png"), raster(blocks, 64))
    write_plain_pgm(os.path.join(out, "blob.pgm"), raster(blob, 32))
    write_plain_pgm(os.path.join(out, "cross.pgm"), raster(cross, 32))
    return 0


if __name__ == "__main__":
    sys.exit(main())
