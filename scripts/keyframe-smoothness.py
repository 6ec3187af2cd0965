#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Smoothness of an arap-interp morph through keyframes (scripts/eval-keyframes.sh, issue 23).

  keyframe-smoothness.py times SEGMENTS FRAMES_PER_SEGMENT EPS
      prints the --times list: SEGMENTS * FRAMES_PER_SEGMENT + 1 even frames, then T - EPS, T,
      T + EPS for every keyframe T = j / SEGMENTS (one side only at 0 and 1).
  keyframe-smoothness.py measure MESH.json FRAMES.json SEGMENTS FRAMES_PER_SEGMENT EPS LOOP
      prints one line of key=value:
        inverted        most inverted triangles (signed area <= 0) in any frame
        keyframe_error  largest |frame - shape| at the keyframe times (the mesh's own shapes)
        jump_ratio      largest per-frame rotation step / median per-frame step, where a frame's
                        step is max over triangles of |rotation change| between consecutive frames
        velocity_change largest relative change of the vertex velocity at an inner keyframe (and,
                        with LOOP=1, at the loop's seam): |v+ - v-| / max(|v+|, |v-|) over all
                        vertices (Frobenius), v+- one-sided difference quotients with step EPS
"""
import json
import math
import sys


def even_times(segments, per):
    n = segments * per
    return [i / n for i in range(n + 1)]


def keyframe_times(segments):
    return [j / segments for j in range(segments + 1)]


def velocity_times(segments, eps):
    out = []
    for t in keyframe_times(segments):
        if t > 0:
            out.append(t - eps)
        out.append(t)
        if t < 1:
            out.append(t + eps)
    return out


def fmt(t):
    return repr(float(t))


def shapes_of(mesh):
    if mesh.get("version") == 3:
        return [s["vertices"] for s in mesh["shapes"]]
    return [mesh["source"]["vertices"], mesh["target"]["vertices"]]


def inverted(V, F):
    bad = 0
    for a, b, c in F:
        ax, ay = V[a]
        bx, by = V[b]
        cx, cy = V[c]
        if (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) <= 0:
            bad += 1
    return bad


def difference(U, V):
    return max(max(abs(u[0] - v[0]), abs(u[1] - v[1])) for u, v in zip(U, V))


def measure(mesh_file, frames_file, segments, per, eps, loop):
    mesh = json.load(open(mesh_file))
    morph = json.load(open(frames_file))
    shapes = shapes_of(mesh)
    F = morph["triangles"]
    frames = morph["frames"]
    n_even = segments * per + 1
    even, rest = frames[:n_even], frames[n_even:]
    worst_inverted = max(inverted(f["vertices"], F) for f in frames)
    by_t = {}
    for f in rest:
        by_t[f["t"]] = f["vertices"]
    key_error = 0.0
    for j, t in enumerate(keyframe_times(segments)):
        key_error = max(key_error, difference(by_t[t], shapes[j % len(shapes)]))
    steps = []
    for f0, f1 in zip(even, even[1:]):
        steps.append(max(abs(b - a) for a, b in zip(f0["rotations"], f1["rotations"])))
    ordered = sorted(steps)
    median = ordered[len(ordered) // 2]
    jump_ratio = max(steps) / median if median > 0 else float("inf")

    def velocity(t0, t1):
        U, V = by_t[t0], by_t[t1]
        return [((v[0] - u[0]) / eps, (v[1] - u[1]) / eps) for u, v in zip(U, V)]

    def change(vm, vp):
        d = math.sqrt(sum((p[0] - m[0]) ** 2 + (p[1] - m[1]) ** 2 for m, p in zip(vm, vp)))
        norm = max(math.sqrt(sum(x * x + y * y for x, y in v)) for v in (vm, vp))
        return d / norm if norm > 0 else 0.0

    changes = []
    keys = keyframe_times(segments)
    for t in keys[1:-1]:
        changes.append(change(velocity(t - eps, t), velocity(t, t + eps)))
    if loop:
        changes.append(change(velocity(1 - eps, 1.0), velocity(0.0, eps)))
    vel = max(changes) if changes else 0.0
    print(f"inverted={worst_inverted} keyframe_error={key_error:.3g} jump_ratio={jump_ratio:.4g} "
          f"velocity_change={vel:.4g}")


def main(argv):
    if len(argv) >= 5 and argv[1] == "times":
        segments, per, eps = int(argv[2]), int(argv[3]), float(argv[4])
        print(",".join(fmt(t) for t in even_times(segments, per) + velocity_times(segments, eps)))
        return 0
    if len(argv) == 8 and argv[1] == "measure":
        measure(argv[2], argv[3], int(argv[4]), int(argv[5]), float(argv[6]), argv[7] == "1")
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
