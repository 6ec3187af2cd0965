#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads the polygon-pair corpus (testdata/polygons/corpus.txt: `name`, `source` and `target`
lines, coordinates as x y pairs) and, run as a script, writes each pair as two polygon JSON files.

Usage: scripts/corpus.py CORPUS DIR   writes DIR/corpus-NAME.source.json and .target.json
"""
import json
import sys


def read_corpus(path):
    """{name: {"source": [(x, y), ...], "target": [...]}}, in file order."""
    pairs, name = {}, None
    for line in open(path):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        if f[0] == "name":
            name = f[1]
        elif f[0] in ("source", "target"):
            xy = [float(v) for v in f[1:]]
            pairs.setdefault(name, {})[f[0]] = [(xy[i], xy[i + 1]) for i in range(0, len(xy), 2)]
    return pairs


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("Usage: ")[1].strip())
    for name, pair in read_corpus(sys.argv[1]).items():
        for side, polygon in pair.items():
            with open(f"{sys.argv[2]}/corpus-{name}.{side}.json", "w") as out:
                json.dump({"version": 1, "polygon": [list(p) for p in polygon]}, out)
