#!/usr/bin/python3
"""Stage timings of two sharplines builds on the same clouds, in alternated runs (A B B A ...),
so that a change of the machine's load hits both alike: the check that a refactoring made no
stage slower (docs/PERFORMANCE.md, "Two builds compared").

  scripts/compare_timings.py BIN_A BIN_B CLOUD... [--runs N]   (N per build and cloud, default 5)

Prints a markdown table of the median of each report timing (seconds) per cloud and build.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

KEYS = ["order", "neighbours", "rings", "normals", "region_growing", "outliers", "noise", "border", "graph", "total"]


def main(argv):
    runs = 5
    if "--runs" in argv:
        i = argv.index("--runs")
        runs = int(argv[i + 1])
        del argv[i:i + 2]
    if len(argv) < 3:
        sys.exit(__doc__)
    builds = {"A": argv[0], "B": argv[1]}
    clouds = argv[2:]
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        lines, report = os.path.join(tmp, "lines.ply"), os.path.join(tmp, "report.json")
        for cloud in clouds:
            for rep in range(runs):
                order = ["A", "B"] if rep % 2 == 0 else ["B", "A"]
                for name in order:
                    subprocess.run([builds[name], "detect", cloud, "-o", lines, "--report", report, "-q"], check=True)
                    with open(report) as f:
                        rows.setdefault((cloud, name), []).append(json.load(f)["timings"])
    print("| cloud | build | " + " | ".join(KEYS) + " |")
    print("|---|---|" + "---:|" * len(KEYS))
    for (cloud, name), timings in rows.items():
        cells = [f"{statistics.median(t[k] for t in timings):.3f}" for k in KEYS]
        print(f"| {os.path.basename(cloud)} | {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
