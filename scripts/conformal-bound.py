#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Upper bounds on the smallest angle any compatible mesh of a corpus pair can reach.

Usage: scripts/conformal-bound.py [CORPUS] [NAME...]
  CORPUS  corpus file (default testdata/polygons/corpus.txt); NAME... the pairs (default: every
          pair of at most 24 vertices; the search over four vertices takes O(n^6) time)

A compatible mesh pair defines a piecewise-linear homeomorphism between the two polygons that
takes input vertex i to input vertex i. If every triangle has all angles of at least theta in both
meshes, each triangle's affine map distorts by at most K(theta) = the largest ratio of singular
values of an affine map between two triangles whose angles are all >= theta; so the map is
K(theta)-quasiconformal. A quasiconformal map changes the modulus of a quadrilateral (the polygon
with four marked boundary vertices a < b < c < d) by at most its K. The modulus (extremal length
between the arcs a..b and c..d) is at least dist(a..b, c..d)^2 / area, and at most
area / dist(b..c, d..a)^2 (the reciprocal of the conjugate family's). So every four input vertices
give K >= dist_P(a..b, c..d)^2 dist_Q(b..c, d..a)^2 / (area_P area_Q) (and the same with P and Q
swapped), and the mesh's smallest angle over both meshes is below every theta with K(theta) less
than that. K(theta) is the largest over a grid of angle triples (steps of (180 - 3 theta) / 20
degrees; the largest values lie at the extreme shapes, which the grid contains).

Prints per pair the largest lower bound on K, its four vertices, and the angle that no compatible
mesh reaches in both meshes at once; 60 means the argument does not restrict the pair.
"""
import functools
import itertools
import math
import os
import sys

from corpus import read_corpus


def point_segment(x, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    den = dx * dx + dy * dy
    t = 0.0 if den == 0 else max(0.0, min(1.0, ((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / den))
    return math.hypot(x[0] - a[0] - t * dx, x[1] - a[1] - t * dy)


def segment_distance(p, q, a, b):
    def cross(o, u, v):
        return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0])

    if cross(p, q, a) * cross(p, q, b) < 0 and cross(a, b, p) * cross(a, b, q) < 0:
        return 0.0
    return min(point_segment(p, a, b), point_segment(q, a, b), point_segment(a, p, q),
               point_segment(b, p, q))


class ArcDistances:
    """Distances between boundary arcs of P, from the distances between its edges."""

    def __init__(self, P):
        n = len(P)
        self.n = n
        self.d = [[segment_distance(P[e], P[(e + 1) % n], P[f], P[(f + 1) % n]) for f in range(n)]
                  for e in range(n)]

    def __call__(self, i, j, k, l):
        edges = lambda a, b: range(a, b) if a < b else list(range(a, self.n)) + list(range(b))
        return min(self.d[e][f] for e in edges(i, j) for f in edges(k, l))


def area(P):
    n = len(P)
    return abs(sum(P[i][0] * P[(i + 1) % n][1] - P[(i + 1) % n][0] * P[i][1] for i in range(n))) / 2


def distortion_bound(P, Q):
    """The largest lower bound on K over all four input vertices, and those vertices."""
    best, where = 1.0, None
    den = area(P) * area(Q)
    dp, dq = ArcDistances(P), ArcDistances(Q)
    for a, b, c, d in itertools.combinations(range(len(P)), 4):
        for X, Y in ((dp, dq), (dq, dp)):
            for q in ((a, b, c, d), (b, c, d, a)):
                k = X(q[0], q[1], q[2], q[3]) ** 2 * Y(q[1], q[2], q[3], q[0]) ** 2 / den
                if k > best:
                    best, where = k, (a, b, c, d)
    return best, where


def triangle_edges(alpha, beta):
    """Edge vectors from vertex 0 of the triangle with angles alpha, beta (degrees) at 0 and 1."""
    a, b = math.radians(alpha), math.radians(beta)
    length = math.sin(b) / math.sin(a + b)
    return (1.0, 0.0), (length * math.cos(a), length * math.sin(a))


def affine_distortion(t1, t2):
    """Ratio of the singular values of the affine map taking triangle t1 onto t2 (same labels)."""
    (p, q), (r, s) = t1  # columns of E1: (p, q) and (r, s)
    (u, v), (w, z) = t2
    det = p * s - r * q
    a11, a12 = (u * s - w * q) / det, (w * p - u * r) / det
    a21, a22 = (v * s - z * q) / det, (z * p - v * r) / det
    frob = a11 * a11 + a12 * a12 + a21 * a21 + a22 * a22
    jac = abs(a11 * a22 - a12 * a21)
    s1 = math.sqrt((frob + math.sqrt(max(frob * frob - 4.0 * jac * jac, 0.0))) / 2.0)
    return s1 * s1 / jac


@functools.lru_cache(maxsize=None)
def max_distortion(theta, steps=20):
    grid = []
    for i in range(steps + 1):
        for j in range(steps + 1):
            alpha = theta + (180.0 - 3.0 * theta) * i / steps
            beta = theta + (180.0 - 3.0 * theta) * j / steps
            if 180.0 - alpha - beta >= theta - 1e-9:
                grid.append(triangle_edges(alpha, beta))
    return max(affine_distortion(x, y) for x in grid for y in grid)


def angle_bound(k):
    """The smallest theta (0.5-degree steps) with max_distortion(theta) < k: no mesh reaches it."""
    theta = 0.5
    while theta < 60.0 and max_distortion(theta) >= k:
        theta += 0.5
    return theta


def main(argv):
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    args = argv[1:]
    path = os.path.join(root, "testdata", "polygons", "corpus.txt")
    if args and os.path.isfile(args[0]):
        path, args = args[0], args[1:]
    pairs = read_corpus(path)
    for name in args:
        if name not in pairs:
            print(f"conformal-bound: {path}: no pair named {name}", file=sys.stderr)
            return 2
    names = args or [n for n in pairs if len(pairs[n]["source"]) <= 24]
    print("pair                        K >=  (vertices)          min angle over both meshes < (deg)")
    for name in names:
        k, where = distortion_bound(pairs[name]["source"], pairs[name]["target"])
        theta = angle_bound(k)
        shown = "-" if where is None else " ".join(str(v) for v in where)
        print(f"{name:<26} {k:8.1f}  ({shown:<16})  {theta:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
