#!/usr/bin/python3
"""The corpus section of docs/QUALITY.md: every part of data/corpus/parts.tsv sampled (uniform
and scanner, noise 0, 0.1, 0.3, 1.0 s), detected and scored with the command line, as a user
would run it. Prints markdown; writes one picture per part (clean uniform cloud, the lines found,
the ground truth) into IMAGES.

    corpus_quality.py SHARPLINES CORPUS_DIR IMAGES_DIR [--parts a,b] [--noise 0,0.3] [--sampling uniform]
                      [--detect-args "--sharp-angle 20"]

Median: the median distance, in s, from the predicted sharp lines (sampled every s/4; 2000
samples at most, evenly spread) to the
nearest true crease (GT sharp or ambiguous: a line on a shallow crease is not misplaced), the
exact point-to-segment distance. The evaluator gives means (chamfer) only.
"""
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def manifest():
    rows = []
    with open(os.path.join(ROOT, "data", "corpus", "parts.tsv"), encoding="utf-8") as f:
        header = None
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            cells = line.rstrip("\n").split("\t")
            if header is None:
                header = cells
                continue
            rows.append(dict(zip(header, cells)))
    return rows


def read_obj(path):
    """An OBJ line file as written by sharplines: positions (V, 3), the comment lines after each
    `v` ({vertex: [words after #]}) and the curves [(vertex indices, group, [comment words after
    its `l`])]. Every table script reads its lines through this."""
    verts, vertex_comments, curves, group, last = [], {}, [], "sharp", None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                verts.append([float(w[1]), float(w[2]), float(w[3])])
                last = "v"
            elif w[0] == "g" and len(w) > 1:
                group = w[1]
            elif w[0] == "l":
                curves.append(([int(i.split("/")[0]) - 1 for i in w[1:]], group, []))
                last = "l"
            elif w[0] == "#" and len(w) > 1:
                if last == "v" and verts:
                    vertex_comments.setdefault(len(verts) - 1, []).append(w[1:])
                elif last == "l" and curves:
                    curves[-1][2].append(w[1:])
    return np.array(verts, dtype=float).reshape(-1, 3), vertex_comments, curves


def read_obj_lines(path):
    """Segments of an OBJ line file, per group name: {group: (A, B)} arrays of segment ends."""
    V, _, curves = read_obj(path)
    groups = {}
    for idx, group, _ in curves:
        groups.setdefault(group, []).extend(zip(idx[:-1], idx[1:]))
    out = {}
    for g, segs in groups.items():
        s = np.array(segs, dtype=np.int64).reshape(-1, 2)
        out[g] = (V[s[:, 0]], V[s[:, 1]])
    return out


def sample_segments(A, B, step):
    pts = []
    for a, b in zip(A, B):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        t = (np.arange(n) + 0.5) / n
        pts.append(a + t[:, None] * (b - a))
    return np.concatenate(pts) if pts else np.zeros((0, 3))


def distances_to_segments(P, A, B, chunk=64):
    """Exact distance from each point of P to the nearest segment (A[i], B[i]). P are samples
    along lines, so consecutive ones are close: each chunk of them is measured only to the
    segments whose box lies within (the distance of the chunk's first point + the chunk's
    size) of the chunk's box, which holds every chunk point's nearest segment."""
    D = B - A
    L2 = np.maximum((D * D).sum(1), 1e-300)
    lo, hi = np.minimum(A, B), np.maximum(A, B)

    def exact(p, a, d, l2):
        t = np.clip(((p[:, None, :] - a) * d).sum(2) / l2, 0.0, 1.0)
        e = p[:, None, :] - (a + t[..., None] * d)
        return np.sqrt((e * e).sum(2).min(1))

    out = np.empty(len(P))
    for i in range(0, len(P), chunk):
        p = P[i:i + chunk]
        plo, phi = p.min(0), p.max(0)
        bound = exact(p[:1], A, D, L2)[0] + np.linalg.norm(phi - plo)
        gap = np.maximum(0.0, np.maximum(lo - phi, plo - hi))
        near = (gap * gap).sum(1) <= bound * bound * (1 + 1e-12)
        out[i:i + chunk] = exact(p, A[near], D[near], L2[near])
    return out


def median_distance(pred_path, gt_path, s):
    pred, gt = read_obj_lines(pred_path), read_obj_lines(gt_path)
    if "sharp" not in pred:
        return float("nan")
    truth = [gt[g] for g in ("sharp", "ambiguous") if g in gt]
    if not truth:
        return float("inf")
    A = np.concatenate([t[0] for t in truth])
    B = np.concatenate([t[1] for t in truth])
    P = sample_segments(*pred["sharp"], s / 4)
    # 2000 evenly spread samples at most: the median moves by less than 0.01 s (measured on
    # the corpus) and this costs 0.1-0.5 s instead of 2-10 s a run.
    P = P[np.linspace(0, len(P) - 1, min(len(P), 2000)).astype(np.int64)]
    return float(np.median(distances_to_segments(P, A, B))) / s


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"corpus_quality: {' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
    return r.stdout


def gt_spacing(gt_path):
    with open(gt_path) as f:
        for line in f:
            if line.startswith("# spacing"):
                return float(line.split()[2])
    sys.exit(f"corpus_quality: {gt_path} records no spacing")


def fmt(x, digits=3):
    return "-" if x != x else ("inf" if x == float("inf") else f"{x:.{digits}f}")


FEATURES = [("fillets", "fillets, rounded edges"), ("shallow", "creases of 30-60 deg"), ("thin", "thin walls"),
            ("holes", "small holes, bosses"), ("engraved", "engraved, dimpled"), ("curved", "curved meets curved")]


def print_parts(parts):
    """The parts, where they come from, and which feature kinds each covers."""
    print("| part | package | file | licence | converted | " + " | ".join(f[1] for f in FEATURES) + " |")
    print("|---|---|---|---|---|" + "---|" * len(FEATURES))
    for p in parts:
        have = p["features"].split(",")
        marks = " | ".join("x" if f[0] in have else "" for f in FEATURES)
        print(f"| [{p['name']}](images/corpus_{p['name']}.png) | {p['package']} {p['version']} | "
              f"`{os.path.basename(p['path'])}` | {p['licence']} | {p['convert']} | {marks} |")
    print()


def print_pictures(parts):
    print()
    for p in parts:
        print(f"![{p['name']}: the lines found (left) and the ground truth (right)](images/corpus_{p['name']}.png)")
        print()


def parse_args(argv, defaults, positional, usage):
    """`--name value` options over `defaults` (a dict), and exactly `positional` other
    arguments; exits with `usage` otherwise. Returns (options, positional arguments). Every
    table script also takes --detect-args "ARGS": options added to each detect run (to measure
    a parameter without a build of its own); detect_args(opts) splits them."""
    args, opts = argv[1:], {"--detect-args": "", **defaults}
    for k in list(opts):
        if k in args:
            i = args.index(k)
            opts[k] = args[i + 1]
            del args[i:i + 2]
    if len(args) != positional:
        sys.exit(usage)
    return opts, args


def detect_args(opts):
    """The --detect-args of parse_args, as a list of command-line words."""
    return shlex.split(opts["--detect-args"])


def corpus_parts(corpus, wanted=None):
    """The manifest's parts extracted into `corpus` (NAME.stl), only those named in the
    comma-separated `wanted` when given."""
    parts = [p for p in manifest() if os.path.exists(os.path.join(corpus, p["name"] + ".stl"))]
    if wanted:
        parts = [p for p in parts if p["name"] in wanted.split(",")]
    return parts


def main(argv):
    opts, (exe, corpus, images) = parse_args(
        argv, {"--parts": None, "--noise": "0,0.1,0.3,1.0", "--sampling": "uniform,scanner"}, 3, __doc__)
    parts = corpus_parts(corpus, opts["--parts"])
    if not parts:
        sys.exit(f"corpus_quality: no part of the manifest in {corpus}: run scripts/corpus.sh first")
    print_parts(parts)
    noises = opts["--noise"].split(",")
    samplings = opts["--sampling"].split(",")
    print("| part | sampling | noise | est. noise | points | P | R | F1 | endpoints | chamfer | median | ambiguous | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    means = {}
    with tempfile.TemporaryDirectory() as tmp:
        cloud, gt, lines, rep = (os.path.join(tmp, n) for n in ("cloud.ply", "gt.obj", "lines.obj", "report.json"))
        for p in parts:
            mesh = os.path.join(corpus, p["name"] + ".stl")
            for sampling in samplings:
                for noise in noises:
                    run([exe, "sample", mesh, "-o", cloud, "--gt", gt, "--points", p["points"], "--noise", noise,
                         "--sampling", sampling, "--seed", "1"])
                    t0 = time.monotonic()
                    run([exe, "detect", cloud, "-o", lines, "--report", rep, "--quiet"] + detect_args(opts))
                    seconds = time.monotonic() - t0
                    e = json.loads(run([exe, "eval", lines, gt, "--which", "sharp", "--json"]))
                    with open(rep) as f:
                        report = json.load(f)
                    s = gt_spacing(gt)
                    est = report["measure"]["noise"] / s
                    med = median_distance(lines, gt, s)
                    chamfer = e["chamfer"] / s if isinstance(e["chamfer"], (int, float)) else float("inf")
                    amb_share = e.get("ambiguous_share", float("nan"))
                    endpoints = e["predicted"]["endpoints"]
                    print(f"| {p['name']} | {sampling} | {noise} | {fmt(est)} | {p['points']} | {fmt(e['precision'])} | "
                          f"{fmt(e['recall'])} | {fmt(e['f1'])} | {endpoints} | {fmt(chamfer)} | {fmt(med)} | "
                          f"{fmt(amb_share)} | {seconds:.2f} |", flush=True)
                    m = means.setdefault((sampling, noise), [])
                    m.append((est, e["precision"], e["recall"], e["f1"], endpoints, chamfer, med, seconds))
                    if sampling == samplings[0] and noise == noises[0]:
                        picture = os.path.join(images, f"corpus_{p['name']}.png")
                        run([exe, "render", cloud, "--lines", lines, "--gt", gt, "--size", "640x320", "-o", picture])
    print()
    print("Mean over the parts, per sampling and noise level (chamfer and median: medians over the parts,")
    print("a part with no line at all having an infinite chamfer and median, and a precision of 1):")
    print()
    print("| sampling | noise | est. noise | P | R | F1 | endpoints | chamfer (median) | median (median) | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (sampling, noise), rows in means.items():
        a = np.array(rows, dtype=float)
        mean = a.mean(0)
        # A part with no line has no median distance (nan): infinitely far, as its chamfer.
        med = np.median(np.where(np.isnan(a), np.inf, a), 0)
        print(f"| {sampling} | {noise} | {fmt(mean[0])} | {fmt(mean[1])} | {fmt(mean[2])} | {fmt(mean[3])} | "
              f"{mean[4]:.1f} | {fmt(med[5])} | {fmt(med[6])} | {mean[7]:.2f} |")
    print_pictures(parts)


if __name__ == "__main__":
    main(sys.argv)
