#!/usr/bin/python3
"""The CAD fit measured (issue 24, docs/QUALITY.md "CAD fit"): for each analytic shape (and,
with --corpus DIR, the parts sampled from DIR/*.stl), generate a cloud, detect its lines with
the fitted network (--fit-report), fit the ground truth itself for the count a perfect
detection would give, and score the fitted curves (drawn as polylines: `fit -o .obj` with the
same tolerance) against the true edges with `sharplines eval`. Prints a Markdown table.

  /usr/bin/python3 scripts/fit_table.py [--cli build/sharplines] [--points 20000] [--noise 0 0.5]
                                        [--corpus build/corpus] [--parts 6]
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

SHAPES = ["cube", "brick", "lblock", "opencube", "cone", "cylinders"]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"fit_table: {' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    return r.stdout


def counts(fit):
    c = fit["counts"]
    return f"{c['line']}/{c['arc']}/{c['circle']}/{c['spline']}"


def true_curves(gt):
    return sum(1 for line in open(gt) if line.startswith("l "))


def measure(cli, tmp, name, cloud, gt, s):
    rep, fr = os.path.join(tmp, name + "_r.json"), os.path.join(tmp, name + "_f.json")
    lines, fitted = os.path.join(tmp, name + ".obj"), os.path.join(tmp, name + "_fit.obj")
    t0 = time.monotonic()
    run([cli, "detect", cloud, "-o", lines, "--report", rep, "--fit-report", fr, "--quiet"])
    detect_s = time.monotonic() - t0
    fit = json.load(open(fr))
    tol = fit["tolerance"]
    run([cli, "fit", lines, "-o", fitted, "--fit-tolerance", repr(tol), "--quiet"])
    gt_report = os.path.join(tmp, name + "_gt_f.json")
    run([cli, "fit", gt, "-o", os.path.join(tmp, name + "_gt.dxf"), "--fit-report", gt_report, "--quiet"])
    gt_fit = json.load(open(gt_report))
    ev_fit = json.loads(run([cli, "eval", fitted, gt, "--json"]))
    ev_raw = json.loads(run([cli, "eval", lines, gt, "--json"]))
    maxdev = max((c["max_deviation"] for c in fit["curve_list"]), default=0.0)
    return (f"| {name} | {true_curves(gt)} | {counts(gt_fit)} | {counts(fit)} | {fit['primitives']} | "
            f"{tol / s:.2f} | {maxdev / s:.2f} | {ev_raw['hausdorff_s']:.2f} | {ev_fit['hausdorff_s']:.2f} | "
            f"{ev_fit['chamfer_s']:.3f} | {ev_fit['f1']:.3f} | {fit['seconds']:.3f} | {detect_s:.2f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=os.path.join(os.path.dirname(__file__), "..", "build", "sharplines"))
    ap.add_argument("--points", type=int, default=20000)
    ap.add_argument("--noise", type=float, nargs="*", default=[0.0, 0.5])
    ap.add_argument("--corpus", default="")
    ap.add_argument("--parts", type=int, default=6)
    a = ap.parse_args()
    print("| shape | true curves | GT fitted L/A/C/S | detected fitted L/A/C/S | primitives | tolerance (s) | "
          "max dev. from polyline (s) | Hausdorff polyline (s) | Hausdorff fitted (s) | Chamfer fitted (s) | "
          "F1 fitted | fit time (s) | detect+fit (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for noise in a.noise:
            for shape in SHAPES:
                cloud, gt = os.path.join(tmp, shape + ".ply"), os.path.join(tmp, shape + "_gt.obj")
                run([a.cli, "generate", shape, "--points", str(a.points), "--noise", str(noise), "-o", cloud, "--gt", gt])
                s = float([l.split()[2] for l in open(gt) if l.startswith("# spacing")][0])
                name = shape if noise == 0 else f"{shape} noise {noise:g} s"
                print(measure(a.cli, tmp, name, cloud, gt, s), flush=True)
        if a.corpus:
            for stl in sorted(glob.glob(os.path.join(a.corpus, "*.stl")))[: a.parts]:
                name = os.path.basename(stl)[:-4]
                cloud, gt = os.path.join(tmp, name + ".ply"), os.path.join(tmp, name + "_gt.obj")
                run([a.cli, "sample", stl, "--points", str(a.points * 2), "-o", cloud, "--gt", gt])
                s = float([l.split()[2] for l in open(gt) if l.startswith("# spacing")][0])
                print(measure(a.cli, tmp, name, cloud, gt, s), flush=True)


if __name__ == "__main__":
    main()
