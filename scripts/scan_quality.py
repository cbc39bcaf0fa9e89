#!/usr/bin/python3
"""The scan section of docs/QUALITY.md: every part of the corpus scanned by the simulator
(`sharplines sample --scan`, Embree), detected with default parameters and scored as a user
would, with the command line. Prints markdown.

    scan_quality.py SHARPLINES CORPUS_DIR [--parts a,b] [--variants clean,noisy,misregistered] [--detect-args "..."]

Variants (views: 3 to 6, by part, seeded positions; about 65k points):

- clean: range noise 0.1 s along the rays (growing at grazing incidence);
- noisy: range noise 0.5 s and 2% mixed pixels at the silhouettes;
- misregistered: as clean, each view but the first moved rigidly by 0.3 s.

P / R / F1 with the border: sharp and border curves scored together against the ground truth
restricted to what the views saw (scan.hpp: a crease seen on one side only is border, unseen
ones are not scored; where the seen surface ends inside a face, at an occlusion shadow or a
grazing silhouette, is border too, since 2026-12-24); sharp: the sharp curves alone ("-"
where a scan has no sharp truth, as Pump_TopCover's: F1 is undefined there, and the
evaluator's 1 or 0, for no sharp line found or any, swung the mean by 0.07; left out of the
means since 2026-12-25); border F1 likewise. off 1 s / off 2 s: the share of the predicted
line length farther than 1 s (2 s) from the mesh's surface, measured to a dense clean sample
of it (1M points, about 0.25 s apart: distances are over-estimated by at most
about 0.15 s). max off: the largest such distance, in s.
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from corpus_quality import (corpus_parts, detect_args, fmt, gt_spacing, manifest, parse_args, read_obj_lines,  # noqa: E402
                            run, sample_segments)

VARIANTS = {
    "clean": ["--range-noise", "0.1"],
    "noisy": ["--range-noise", "0.5", "--mixed-pixels", "0.02"],
    "misregistered": ["--range-noise", "0.1", "--misregistration", "0.3"],
}


def read_ply_xyz(path):
    """x y z of a binary little-endian float PLY as `sample` writes it."""
    with open(path, "rb") as f:
        header = b""
        while not header.endswith(b"end_header\n"):
            header += f.readline()
        text = header.decode()
        n = int(text.split("element vertex ")[1].split()[0])
        dtype = np.float64 if "property double x" in text else np.float32
        return np.frombuffer(f.read(n * 3 * np.dtype(dtype).itemsize), dtype=dtype).reshape(n, 3).astype(float)


def off_surface(lines, surface_tree, s):
    pred = read_obj_lines(lines)
    segs = [pred[g] for g in ("sharp", "border") if g in pred]
    if not segs:
        return float("nan"), float("nan"), float("nan")
    A = np.concatenate([a for a, _ in segs])
    B = np.concatenate([b for _, b in segs])
    P = sample_segments(A, B, s / 4)
    d = surface_tree.query(P)[0] / s
    return float((d > 1.0).mean()), float((d > 2.0).mean()), float(d.max())


def main(argv):
    opts, (exe, corpus) = parse_args(argv, {"--parts": None, "--variants": "clean,noisy,misregistered"}, 2, __doc__)
    parts = corpus_parts(corpus, opts["--parts"])
    if not parts:
        sys.exit(f"scan_quality: no part of the manifest in {corpus}: run scripts/corpus.sh first")
    variants = opts["--variants"].split(",")
    print(__doc__[__doc__.index("Variants"):].strip())
    print()
    print("| part | variant | views | points | est. noise | P | R | F1 | sharp F1 | border F1 | endpoints | off 1 s | off 2 s | max off |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    means = {}
    with tempfile.TemporaryDirectory() as tmp:
        cloud, gt, lines, rep, dense = (os.path.join(tmp, n) for n in ("c.ply", "gt.obj", "l.obj", "r.json", "d.ply"))
        order = [q["name"] for q in manifest()]  # views by the part's place in the manifest, not in --parts
        for p in parts:
            index = order.index(p["name"])
            mesh = os.path.join(corpus, p["name"] + ".stl")
            run([exe, "sample", mesh, "-o", dense, "--points", "1000000", "--seed", "9"])
            tree = cKDTree(read_ply_xyz(dense))
            views = str(3 + index % 4)
            for variant in variants:
                out = run([exe, "sample", mesh, "-o", cloud, "--gt", gt, "--scan", views, "--points", "65000",
                           "--seed", "1", *VARIANTS[variant]])
                points = int(out.split(" points, s ")[0].split()[-1])
                run([exe, "detect", cloud, "-o", lines, "--report", rep, "--quiet"] + detect_args(opts))
                s = gt_spacing(gt)
                scores = {w: json.loads(run([exe, "eval", lines, gt, "--which", w, "--json"])) for w in ("all", "sharp", "border")}
                with open(rep) as f:
                    report = json.load(f)
                est = report["measure"]["noise"] / s
                off1, off2, worst = off_surface(lines, tree, s)
                a = scores["all"]
                # No truth of a kind: its F1 is undefined ("-", left out of the means).
                sharp_f1, border_f1 = (scores[w]["f1"] if scores[w]["gt_length"] > 0 else float("nan")
                                       for w in ("sharp", "border"))
                print(f"| {p['name']} | {variant} | {views} | {points} | {fmt(est)} | {fmt(a['precision'])} | "
                      f"{fmt(a['recall'])} | {fmt(a['f1'])} | {fmt(sharp_f1)} | {fmt(border_f1)} | "
                      f"{a['predicted']['endpoints']} | {fmt(off1)} | {fmt(off2)} | {fmt(worst, 1)} |", flush=True)
                means.setdefault(variant, []).append((a["precision"], a["recall"], a["f1"], sharp_f1, border_f1, off1,
                                                      off2, worst))
    print()
    print("Mean over the parts:")
    print()
    print("| variant | P | R | F1 | sharp F1 | border F1 | off 1 s | off 2 s | max off (worst part) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for variant, rows in means.items():
        x = np.array(rows, dtype=float)
        m = np.nanmean(x, 0)
        print(f"| {variant} | {fmt(m[0])} | {fmt(m[1])} | {fmt(m[2])} | {fmt(m[3])} | {fmt(m[4])} | {fmt(m[5])} | "
              f"{fmt(m[6])} | {fmt(np.nanmax(x[:, 7]), 1)} |")


if __name__ == "__main__":
    main(sys.argv)
