#!/usr/bin/python3
"""The corpus tables of docs/LOCALISATION.md: parts of data/corpus/parts.tsv sampled, detected
with and without the localisation stage (--no-localise), and scored: F1 at T = 2 s and 1 s,
chamfer and median line-to-edge distance (in s, as scripts/corpus_quality.py measures them),
the topology of the lines (report "lines") and the localisation's time and unfitted vertices.

    localise_quality.py SHARPLINES CORPUS_DIR [--parts a,b] [--noise 0,0.3] [--sampling uniform] [--detect-args "..."]
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import corpus_quality as cq  # noqa: E402


def main(argv):
    opts, (exe, corpus) = cq.parse_args(argv, {"--parts": None, "--noise": "0,0.3", "--sampling": "uniform"}, 2,
                                        __doc__)
    parts = cq.corpus_parts(corpus, opts["--parts"])
    print("| part | sampling | noise | localise | F1 | F1 at 1 s | chamfer | median | curves | junctions | cycles | "
          "endpoints | unfitted | localise s | detect s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        cloud, gt, lines, rep = (os.path.join(tmp, n) for n in ("cloud.ply", "gt.obj", "lines.obj", "report.json"))
        for p in parts:
            mesh = os.path.join(corpus, p["name"] + ".stl")
            for sampling in opts["--sampling"].split(","):
                for noise in opts["--noise"].split(","):
                    cq.run([exe, "sample", mesh, "-o", cloud, "--gt", gt, "--points", p["points"], "--noise", noise,
                            "--sampling", sampling, "--seed", "1"])
                    s = cq.gt_spacing(gt)
                    for on in (False, True):
                        cq.run([exe, "detect", cloud, "-o", lines, "--report", rep, "--quiet"] + cq.detect_args(opts) +
                               ([] if on else ["--no-localise"]))
                        e2 = json.loads(cq.run([exe, "eval", lines, gt, "--which", "sharp", "--json"]))
                        e1 = json.loads(cq.run([exe, "eval", lines, gt, "--which", "sharp", "--json", "--tol", str(s)]))
                        with open(rep) as f:
                            r = json.load(f)
                        chamfer = e2["chamfer"] / s if isinstance(e2["chamfer"], (int, float)) else float("inf")
                        med = cq.median_distance(lines, gt, s)
                        ln, lo = r["lines"], r["localise"]
                        print(f"| {p['name']} | {sampling} | {noise} | {'yes' if on else 'no'} | {cq.fmt(e2['f1'])} | "
                              f"{cq.fmt(e1['f1'])} | {cq.fmt(chamfer)} | {cq.fmt(med)} | {ln['curves']} | "
                              f"{ln['junctions']} | {ln['cycles']} | {ln['endpoints']} | {lo['unfitted']} | "
                              f"{lo['seconds']:.3f} | {r['timings']['total']:.2f} |", flush=True)


if __name__ == "__main__":
    main(sys.argv)
