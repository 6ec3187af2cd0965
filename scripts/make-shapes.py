#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Seeded generator of polygon pairs for evaluating ct-triangulate and ct-refine on shapes made by
the project (a second source next to Kimia-99): smooth blobs, stars, combs, spirals and bent
strips (a limb straight in one shape and bent at one or two joints in the other), each simple and
counter-clockwise, about 100 units across.

Usage: scripts/make-shapes.py SEED COUNT DIR
  writes DIR/gen-K-FAMILY.source.json and .target.json (polygon JSON, docs/formats.md) for
  K = 0 .. COUNT-1, the pair families taken in turn; the same SEED gives the same files.
  Each polygon has its own vertex count (40 to 160), spread by arc length.
"""
import json
import math
import random
import sys

FAMILIES = [("blob", "blob"), ("blob", "star"), ("comb", "blob"), ("spiral", "bent"),
            ("bent", "bent"), ("star", "comb"), ("comb", "comb"), ("spiral", "blob")]


def resample(points, n):
    """n points spread by arc length along the closed polyline `points`."""
    lengths = [math.dist(points[i], points[(i + 1) % len(points)]) for i in range(len(points))]
    total = sum(lengths)
    out, i, walked = [], 0, 0.0
    for k in range(n):
        s = total * k / n
        while walked + lengths[i] < s:
            walked += lengths[i]
            i += 1
        t = (s - walked) / lengths[i] if lengths[i] > 0 else 0.0
        a, b = points[i], points[(i + 1) % len(points)]
        out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


def blob(rng):
    terms = [(k, rng.uniform(0.0, 0.35 / k), rng.uniform(0, 2 * math.pi)) for k in range(2, 7)]
    pts = []
    for i in range(720):
        th = 2 * math.pi * i / 720
        r = 50 * (1 + sum(a * math.cos(k * th + ph) for k, a, ph in terms))
        pts.append((r * math.cos(th), r * math.sin(th)))
    return pts


def star(rng):
    spikes = rng.randint(4, 8)
    inner = rng.uniform(0.35, 0.65)
    pts = []
    for i in range(2 * spikes):
        th = math.pi * i / spikes + rng.uniform(-0.15, 0.15) * math.pi / spikes
        r = 50 * (1.0 if i % 2 == 0 else inner) * rng.uniform(0.85, 1.1)
        pts.append((r * math.cos(th), r * math.sin(th)))
    return pts


def comb(rng):
    teeth = rng.randint(3, 6)
    width, base = 100.0, rng.uniform(15, 30)
    gaps = [rng.uniform(0.5, 1.5) for _ in range(2 * teeth + 1)]
    scale = width / sum(gaps)
    xs = [0.0]
    for g in gaps:
        xs.append(xs[-1] + g * scale)
    pts = [(0.0, 0.0), (width, 0.0), (width, base)]
    # Across the top from right to left: a gap, a tooth, a gap, ... (counter-clockwise).
    for j in range(2 * teeth, -1, -1):  # slot j spans xs[j] .. xs[j + 1]
        x_left, x_right = xs[j], xs[j + 1]
        if j % 2 == 0:  # teeth in the odd slots
            continue
        h = base + rng.uniform(25, 70)
        pts += [(x_right, base), (x_right, h), (x_left, h), (x_left, base)]
    pts.append((0.0, base))
    return [(x - 50, y - 40) for x, y in pts]


def offset_polyline(center, half_width):
    """Left side forward and right side back of a thick polyline (miter joins)."""
    def normal(a, b):
        dx, dy = b[0] - a[0], b[1] - a[1]
        n = math.hypot(dx, dy)
        return (-dy / n, dx / n)
    left, right = [], []
    for i, p in enumerate(center):
        if i == 0:
            n = normal(center[0], center[1])
            m = 1.0
        elif i == len(center) - 1:
            n = normal(center[-2], center[-1])
            m = 1.0
        else:
            n1, n2 = normal(center[i - 1], p), normal(p, center[i + 1])
            n = (n1[0] + n2[0], n1[1] + n2[1])
            ln = math.hypot(*n)
            n = (n[0] / ln, n[1] / ln)
            m = 1.0 / max(0.3, n[0] * n1[0] + n[1] * n1[1])
        left.append((p[0] + half_width * m * n[0], p[1] + half_width * m * n[1]))
        right.append((p[0] - half_width * m * n[0], p[1] - half_width * m * n[1]))
    return right + left[::-1]


def spiral(rng):
    turns = rng.uniform(1.2, 2.0)
    pitch = rng.uniform(14, 18)
    center = []
    steps = 200
    for i in range(steps + 1):
        th = 2 * math.pi * turns * i / steps + 1.0
        r = pitch * th / (2 * math.pi) + 5
        center.append((r * math.cos(th), r * math.sin(th)))
    return offset_polyline(center, pitch * rng.uniform(0.2, 0.3))


def bent(rng):
    joints = rng.randint(1, 2)
    lengths = [rng.uniform(30, 50) for _ in range(joints + 1)]
    heading, p = rng.uniform(0, 2 * math.pi), (0.0, 0.0)
    center = [p]
    for k, length in enumerate(lengths):
        if k > 0:
            heading += rng.choice([-1, 1]) * rng.uniform(0.0, 1.6)
        steps = 20
        for s in range(1, steps + 1):
            p = (p[0] + length / steps * math.cos(heading), p[1] + length / steps * math.sin(heading))
            center.append(p)
    return offset_polyline(center, rng.uniform(6, 12))


def area(pts):
    return 0.5 * sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1]
                     for i in range(len(pts)))


def segments_cross(a, b, c, d):
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    return (orient(a, b, c) * orient(a, b, d) < 0) and (orient(c, d, a) * orient(c, d, b) < 0)


def simple(pts):
    n = len(pts)
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            if segments_cross(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]):
                return False
    return True


MAKERS = {"blob": blob, "star": star, "comb": comb, "spiral": spiral, "bent": bent}


def shape(family, rng):
    """A simple counter-clockwise polygon of the family, 40 to 160 vertices."""
    for _ in range(100):
        pts = MAKERS[family](rng)
        if area(pts) < 0:
            pts = pts[::-1]
        # Shapes with corners keep them: resampling adds points along the edges.
        pts = resample(pts, rng.randint(40, 160)) if family in ("blob", "spiral", "bent") else \
            densify(pts, rng.randint(40, 160))
        if simple(pts) and area(pts) > 0:
            return [(round(x, 4), round(y, 4)) for x, y in pts]
    raise RuntimeError(f"no simple {family} polygon in 100 tries")


def densify(pts, n):
    """The corners of pts plus points along its edges, n in all (at least the corners)."""
    n = max(n, len(pts))
    lengths = [math.dist(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
    total = sum(lengths)
    extra = n - len(pts)
    out = []
    for i, p in enumerate(pts):
        out.append(p)
        k = int(round(extra * lengths[i] / total))
        q = pts[(i + 1) % len(pts)]
        for j in range(1, k + 1):
            t = j / (k + 1)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.split("Usage: ")[1].strip())
    seed, count, folder = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    for k in range(count):
        rng = random.Random(seed * 1000 + k)
        families = FAMILIES[k % len(FAMILIES)]
        name = f"gen-{k}-{families[0]}-{families[1]}"
        for side, family in zip(("source", "target"), families):
            with open(f"{folder}/{name}.{side}.json", "w") as out:
                json.dump({"version": 1, "polygon": [list(p) for p in shape(family, rng)]}, out)


if __name__ == "__main__":
    main()
