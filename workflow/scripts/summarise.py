#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reduces the per-pair outputs of the batch workflow into one table (standard library only).

summarise.py OUT_DIR MIN_ANGLE PAIR_DIR...
writes OUT_DIR/summary.csv (one row per pair), OUT_DIR/summary.md (totals, failures, the table)
and OUT_DIR/quality.png (histogram of the smallest angle per pair after refinement). Each file is
written to a temporary name and renamed.
"""
import csv
import io
import json
import os
import struct
import sys
import zlib

COLUMNS = ["pair", "source", "target", "status", "failed_step", "error", "vertices",
           "steiner_points", "triangles", "min_angle_source", "min_angle_target",
           "corner_limit_source", "corner_limit_target", "target_met", "pct_le_20",
           "mean_edge_deformation", "max_inverted", "seconds"]
BIN_DEG, BINS = 2.0, 20  # quality.png: 2-degree bins from 0 to 40 degrees (the last bin is open)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def row(pair_dir):
    status = load(os.path.join(pair_dir, "status.json")) or {
        "status": "failed", "failed_step": "workflow", "error": "no status.json"}
    ev = load(os.path.join(pair_dir, "eval.json")) or {}
    ref = load(os.path.join(pair_dir, "refine.json")) or {}
    interp = load(os.path.join(pair_dir, "interp.json")) or {}
    src, tgt = ev.get("source", {}), ev.get("target", {})
    return {
        "pair": os.path.basename(pair_dir.rstrip("/")),
        "source": os.path.basename(status.get("source") or ""),
        "target": os.path.basename(status.get("target") or ""),
        "status": status["status"],
        "failed_step": status.get("failed_step") or "",
        "error": status.get("error") or "",
        "vertices": ev.get("vertices", ""),
        "steiner_points": ev.get("steiner_points", ""),
        "triangles": ev.get("triangles", ""),
        "min_angle_source": src.get("min_angle", ""),
        "min_angle_target": tgt.get("min_angle", ""),
        "corner_limit_source": src.get("corner_limit", ""),
        "corner_limit_target": tgt.get("corner_limit", ""),
        "target_met": ref.get("target_met", ""),
        "pct_le_20": ev.get("pct_le_20", ""),
        "mean_edge_deformation": ev.get("edge_deformation", {}).get("mean", ""),
        "max_inverted": interp.get("summary", {}).get("max_inverted", ""),
        "seconds": round(sum((status.get("seconds") or {}).values()), 3),
    }


def write_atomically(path, data):
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp")
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def histogram_png(counts, width=420, height=160):
    """Grey-on-white bars, one per bin, heights relative to the largest count; RGB PNG bytes."""
    top = max(counts) or 1
    bar = width // len(counts)
    pixels = [[(255, 255, 255)] * width for _ in range(height)]
    for i, c in enumerate(counts):
        h = round((height - 10) * c / top)
        for y in range(height - h, height):
            for x in range(i * bar + 1, (i + 1) * bar - 1):
                pixels[y][x] = (60, 110, 190)
    for mark in (10, 20, 30):  # dashed vertical lines at 10, 20 and 30 degrees
        x = int(mark / BIN_DEG) * bar
        for y in range(0, height, 4):
            pixels[y][x] = (200, 60, 60)
    raw = b"".join(b"\x00" + bytes(c for p in line for c in p) for line in pixels)

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    out, min_angle, pair_dirs = sys.argv[1], float(sys.argv[2]), sorted(sys.argv[3:])
    rows = [row(d) for d in pair_dirs]
    text = io.StringIO()
    writer = csv.DictWriter(text, COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_atomically(os.path.join(out, "summary.csv"), text.getvalue().encode())

    ok = [r for r in rows if r["status"] == "ok"]
    mismatched = [r for r in rows if r["status"] == "topology-mismatch"]
    failed = [r for r in rows if r["status"] not in ("ok", "topology-mismatch")]
    smallest = [min(r["min_angle_source"], r["min_angle_target"]) for r in ok]
    counts = [0] * BINS
    for a in smallest:
        counts[min(BINS - 1, int(a / BIN_DEG))] += 1
    write_atomically(os.path.join(out, "quality.png"), histogram_png(counts))

    def mean(values):
        return sum(values) / len(values) if values else float("nan")
    met = sum(1 for r in ok if r["target_met"] is True)
    lines = [
        "# Batch summary", "",
        f"{len(rows)} pairs: {len(ok)} ok, "
        + (f"{len(mismatched)} topology-mismatch, " if mismatched else "")
        + f"{len(failed)} failed.", "",
        "| total | value |", "|---|---|",
        f"| pairs ok | {len(ok)} / {len(rows)} |",
        f"| reached min({min_angle:g} degrees, corner limit) in both meshes | {met} / {len(ok)} |",
        f"| smallest angle after refinement, mean over pairs | {mean(smallest):.2f} degrees |",
        f"| smallest angle after refinement, worst pair | {min(smallest) if smallest else float('nan'):.2f} degrees |",
        f"| Steiner points, mean per pair | {mean([r['steiner_points'] for r in ok]):.1f} |",
        f"| frames with an inverted triangle (pairs) | {sum(1 for r in ok if r['max_inverted'] not in ('', 0))} |",
        f"| seconds, all pairs (tool time) | {sum(r['seconds'] for r in rows):.1f} |",
        "",
        f"![smallest angle per pair](quality.png)", "",
        f"quality.png: pairs per {BIN_DEG:g}-degree bin of the smallest angle after refinement, "
        f"0 to {BIN_DEG * BINS:g} degrees (the last bin open), dashed lines at 10, 20 and 30 degrees.", "",
    ]
    if mismatched:
        lines += ["## Topology mismatches (refused by ct-triangulate)", "", "| pair | error |",
                  "|---|---|"]
        lines += [f"| {r['pair']} | {r['error'].replace('|', '/')} |" for r in mismatched]
        lines.append("")
    if failed:
        lines += ["## Failed pairs", "", "| pair | step | error |", "|---|---|---|"]
        lines += [f"| {r['pair']} | {r['failed_step']} | {r['error'].replace('|', '/')} |" for r in failed]
        lines.append("")
    lines += ["## Pairs", "", "| pair | status | vertices | Steiner | min angle (src / tgt) | target met | seconds |",
              "|---|---|---|---|---|---|---|"]
    for r in rows:
        angles = (f"{r['min_angle_source']:.2f} / {r['min_angle_target']:.2f}"
                  if r["status"] == "ok" else "")
        lines.append(f"| {r['pair']} | {r['status']} | {r['vertices']} | {r['steiner_points']} | "
                     f"{angles} | {r['target_met']} | {r['seconds']} |")
    write_atomically(os.path.join(out, "summary.md"), ("\n".join(lines) + "\n").encode())
    print(f"summary: {len(ok)} ok, {len(mismatched)} topology-mismatch, {len(failed)} failed, "
          f"{met} reached the angle target; "
          f"{os.path.join(out, 'summary.md')}")


if __name__ == "__main__":
    main()
