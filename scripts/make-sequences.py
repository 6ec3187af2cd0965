#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Seeded generator of keyframe sequences for scripts/eval-keyframes.sh: sequence I has 3 to 5
simple counter-clockwise polygons (3 + I mod 3) of one vertex count N from 8 to 200, consecutive
shapes from different families of scripts/make-shapes.py (blob, star, comb, spiral, bent),
resampled to N vertices by arc length (a family that gives no simple polygon at N in 50 tries is
replaced by the next one).

Usage: scripts/make-sequences.py SEED COUNT DIR
  writes DIR/seq-I-K.json (polygon JSON) for I = 0 .. COUNT-1 and K = 0 .. 3 + I mod 3 - 1,
  and DIR/sequences.tsv: one line per sequence, "I<TAB>N<TAB>families"; the same SEED gives the
  same files.
"""
import importlib.util
import json
import os
import random
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("make_shapes", os.path.join(here, "make-shapes.py"))
shapes = importlib.util.module_from_spec(spec)
spec.loader.exec_module(shapes)

FAMILIES = ["blob", "star", "comb", "spiral", "bent"]


def polygon(family, n, rng):
    for _ in range(50):
        pts = shapes.MAKERS[family](rng)
        if shapes.area(pts) < 0:
            pts = pts[::-1]
        pts = [(round(x, 4), round(y, 4)) for x, y in shapes.resample(pts, n)]
        if len(set(pts)) == n and shapes.simple(pts) and shapes.area(pts) > 0:
            return pts
    return None


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.split("Usage: ")[1].strip())
    seed, count, folder = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    with open(os.path.join(folder, "sequences.tsv"), "w") as table:
        for i in range(count):
            rng = random.Random(seed * 100000 + i)
            k_count = 3 + i % 3
            n = 8 + (i * 37) % 193
            used = []
            f = rng.randrange(len(FAMILIES))
            for k in range(k_count):
                pts = None
                for step in range(len(FAMILIES)):
                    family = FAMILIES[(f + step) % len(FAMILIES)]
                    pts = polygon(family, n, rng)
                    if pts:
                        break
                if pts is None:
                    sys.exit(f"make-sequences: no simple polygon of {n} vertices")
                used.append(family)
                with open(os.path.join(folder, f"seq-{i}-{k}.json"), "w") as out:
                    json.dump({"version": 1, "polygon": [list(p) for p in pts]}, out)
                f = (FAMILIES.index(family) + 1 + rng.randrange(len(FAMILIES) - 1)) % len(FAMILIES)
            table.write(f"{i}\t{n}\t{','.join(used)}\n")


if __name__ == "__main__":
    main()
