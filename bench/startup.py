#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Start-up benchmark (issue 27): every tool's --version and a few tiny real jobs, run many times.

Prints, per tool, the median wall time and the median peak RSS of `TOOL --version`, and the number
of shared libraries the dynamic loader maps (ldd), with the floor: an empty program without and
with OpenCV core and imgproc (bench/startup_floor.cpp). Then the tiny jobs (wall times of a chain
added): the 12-vertex pair letter_E_vs_T of testdata/polygons/corpus.txt through ct-triangulate
then ct-refine, the same pair through arap-interp (10 frames), and the 12-vertex pair
testdata/polygons/star.json to comb.json through ct-triangulate then ct-refine, where refinement
itself takes some 40 ms (39 Steiner points).

  bench/startup.py [--runs N] [--bin DIR]      (default 51 runs, build/bin)
  BENCH=startup scripts/bench.sh               (the same through the benchmark script)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


GNU_TIME = "/usr/bin/time"  # Debian package time (scripts/setup.sh installs it)
RSS_RUNS = 11


def run_once(argv):
    """Wall seconds of one run of argv, stdout and stderr discarded."""
    with open(os.devnull, "wb") as null:
        start = time.perf_counter()
        code = subprocess.call(argv, stdout=null, stderr=null, stdin=subprocess.DEVNULL)
        wall = time.perf_counter() - start
    if code != 0:
        sys.exit(f"startup: {' '.join(argv)} exited with {code}")
    return wall


def peak_rss_kb(argv, scratch):
    """Peak RSS of one run of argv, in kB, measured by GNU time. Not by os.wait4() here: a child
    forked from Python keeps Python's own peak RSS (some 15 MB) through exec."""
    report = os.path.join(scratch, "rss")
    with open(os.devnull, "wb") as null:
        subprocess.run([GNU_TIME, "-f", "%M", "-o", report] + argv, stdout=null, stderr=null,
                       stdin=subprocess.DEVNULL, check=True)
    with open(report) as f:
        return int(f.read().split()[-1])


def measure(jobs, runs, scratch):
    """jobs: argv lists run one after the other. Median over runs of their summed wall time, and
    median over RSS_RUNS runs of their largest peak RSS (kB; None without GNU time)."""
    walls = [sum(run_once(argv) for argv in jobs) for _ in range(runs)]
    rss = None
    if os.access(GNU_TIME, os.X_OK):
        rss = statistics.median(max(peak_rss_kb(argv, scratch) for argv in jobs)
                                for _ in range(min(runs, RSS_RUNS)))
    return statistics.median(walls), rss


def megabytes(kb):
    return "n/a (no /usr/bin/time)" if kb is None else f"{kb / 1024:.1f} MB"


def corpus_pair(corpus, name, folder):
    """Writes the source and target polygons of corpus case `name` as polygon JSON into folder."""
    case, paths = None, []
    with open(corpus) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "name":
                case = words[1]
            elif words and words[0] in ("source", "target") and case == name:
                v = [float(x) for x in words[1:]]
                paths.append(os.path.join(folder, f"{words[0]}.json"))
                with open(paths[-1], "w") as out:
                    json.dump({"polygon": [v[i:i + 2] for i in range(0, len(v), 2)]}, out)
    if len(paths) != 2:
        sys.exit(f"startup: {corpus}: no case {name}")
    return paths


def shared_libraries(path):
    out = subprocess.run(["ldd", path], capture_output=True, text=True, check=False).stdout
    return sum(1 for line in out.splitlines() if "=>" in line or line.strip().startswith("/"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=51, help="runs per measurement (median)")
    parser.add_argument("--bin", default=os.path.join(ROOT, os.environ.get("MORPHKIT_BUILD_DIR", "build"), "bin"))
    args = parser.parse_args()
    tools = sorted(t for t in os.listdir(args.bin) if os.access(os.path.join(args.bin, t), os.X_OK))
    if not tools:
        sys.exit(f"startup: no tool in {args.bin}")
    print(f"startup: {args.runs} runs each, median; load average {os.getloadavg()[0]:.2f} at the start")
    print("| tool | --version wall | --version RSS | shared libraries |")
    print("|---|---|---|---|")
    tmp_dir = tempfile.TemporaryDirectory()
    tmp = tmp_dir.name
    floors = [os.path.join(os.path.dirname(args.bin), "bench", f)
              for f in ("startup_floor", "startup_floor_opencv")]
    for tool in tools + [f for f in floors if os.access(f, os.X_OK)]:
        path = os.path.join(args.bin, tool)
        wall, rss = measure([[path, "--version"]], args.runs, tmp)
        print(f"| {os.path.basename(path)} | {wall * 1e3:.1f} ms | {megabytes(rss)} | "
              f"{shared_libraries(path)} |",
              flush=True)
    b = lambda t: os.path.join(args.bin, t)
    polygons = os.path.join(ROOT, "testdata", "polygons")
    with tmp_dir:
        source, target = corpus_pair(os.path.join(polygons, "corpus.txt"), "letter_E_vs_T", tmp)
        mesh, refined, frames = (os.path.join(tmp, n) for n in ("mesh.json", "refined.json", "frames.json"))
        chain = [[b("ct-triangulate"), source, target, "-o", mesh],
                 [b("ct-refine"), mesh, "-o", refined]]
        interp = [[b("arap-interp"), refined, "--frames", "10", "-o", frames]]
        hard = [[b("ct-triangulate"), os.path.join(polygons, "star.json"),
                 os.path.join(polygons, "comb.json"), "-o", mesh], chain[1]]
        print()
        print("| tiny job | wall | RSS |")
        print("|---|---|---|")
        for name, jobs in (("ct-triangulate + ct-refine, E to T (12 vertices)", chain),
                           ("arap-interp, E to T, 10 frames", interp),
                           ("ct-triangulate + ct-refine, star to comb (12 vertices)", hard)):
            wall, rss = measure(jobs, args.runs, tmp)
            print(f"| {name} | {wall * 1e3:.1f} ms | {megabytes(rss)} |", flush=True)


if __name__ == "__main__":
    main()
