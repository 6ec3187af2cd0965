#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Draws vertex trajectories through the keyframes, smooth against piecewise (issue 23).

  keyframe-trajectories.py ARAP_INTERP MESH.json OUT.svg [--loop] [--every N] [--frames N]

Runs ARAP_INTERP on the keyframe mesh in both --interpolation modes (N frames, default 121) and
writes an SVG of two panels: the keyframe shapes' outlines (grey), the paths of every N-th
boundary vertex (default 8) through all frames, and the keyframe positions as dots. y points
down, as in the silhouettes' pixel frame.
"""
import json
import os
import subprocess
import sys
import tempfile


def run(tool, mesh, mode, loop, frames, out):
    command = [tool, mesh, "--interpolation", mode, "--frames", str(frames), "--no-rotations",
               "-o", out]
    if loop:
        command.append("--loop")
    subprocess.run(command, check=True)
    return json.load(open(out))


def main(argv):
    args = argv[1:]
    loop = "--loop" in args
    every, frames = 8, 121
    if "--every" in args:
        every = int(args[args.index("--every") + 1])
    if "--frames" in args:
        frames = int(args[args.index("--frames") + 1])
    positional = [a for i, a in enumerate(args) if not a.startswith("--")
                  and (i == 0 or args[i - 1] not in ("--every", "--frames"))]
    if len(positional) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tool, mesh_file, out_file = positional
    mesh = json.load(open(mesh_file))
    shapes = [s["vertices"] for s in mesh["shapes"]] if mesh.get("version") == 3 else [
        mesh["source"]["vertices"], mesh["target"]["vertices"]]
    boundary = mesh["boundary"]
    inputs = [v for v in boundary if v < mesh["num_input_vertices"]][::every]
    with tempfile.TemporaryDirectory() as tmp:
        morphs = {m: run(tool, mesh_file, m, loop, frames, os.path.join(tmp, m + ".json"))
                  for m in ("smooth", "piecewise")}
    points = [p for m in morphs.values() for f in m["frames"] for p in f["vertices"]]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    x0, y0 = min(xs), min(ys)
    size = max(max(xs) - x0, max(ys) - y0) or 1.0
    panel, margin = 420.0, 20.0
    scale = (panel - 2 * margin) / size

    def xy(p, k):
        return (k * panel + margin + (p[0] - x0) * scale, 30 + margin + (p[1] - y0) * scale)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * panel:.0f}" '
           f'height="{panel + 30:.0f}" font-family="sans-serif" font-size="14">',
           '<rect width="100%" height="100%" fill="white"/>']
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
    for k, mode in enumerate(("smooth", "piecewise")):
        morph = morphs[mode]
        keys = morph.get("keyframes", [])
        svg.append(f'<text x="{k * panel + margin:.0f}" y="20">--interpolation {mode}'
                   f'{" --loop" if loop else ""}: {len(inputs)} vertex paths, '
                   f'{len(shapes)} shapes</text>')
        for shape in shapes:
            path = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(shape[v], k) for v in boundary))
            svg.append(f'<polygon points="{path}" fill="none" stroke="#bbbbbb" '
                       f'stroke-width="1"/>')
        for i, v in enumerate(inputs):
            colour = colours[i % len(colours)]
            path = " ".join(f"{x:.1f},{y:.1f}" for x, y in
                            (xy(f["vertices"][v], k) for f in morph["frames"]))
            svg.append(f'<polyline points="{path}" fill="none" stroke="{colour}" '
                       f'stroke-width="1.2"/>')
            for key in keys:
                x, y = xy(key["vertices"][v], k)
                svg.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="2.5" fill="black"/>')
    svg.append("</svg>")
    with open(out_file, "w") as f:
        f.write("\n".join(svg) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
