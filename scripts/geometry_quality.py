#!/usr/bin/python3
"""The curve geometry table of docs/LOCALISATION.md: parts of data/corpus/parts.tsv sampled,
detected, and each predicted vertex's side normals (the OBJ's `# sides` lines) and each curve's
dihedral angle and convexity (`# faces` lines) compared with the mesh the cloud was sampled from.

    geometry_quality.py SHARPLINES CORPUS_DIR [--parts a,b] [--noise 0,0.3] [--sampling uniform] [--detect-args "..."]

Truth: the mesh (STL), its triangles wound consistently over each shell and turned outward
(each shell turned over whole when its signed volume is negative), sampled densely (20 points per s^2 of area) with each sample's triangle normal.
At a predicted vertex x with side normals na, nb, the samples within 2 s of x; for each side,
the samples whose normal is within 20 deg of +-n and whose sign is that of the one nearest x
(the far sheet of a thin wall faces the other way): their mean normal t is the true normal of
that side, and the side is "outward" when n . t > 0; error: the angle between n and t
(unsigned). A vertex is scored when both its sides find such samples and they are two faces
(t_a, t_b more than 20 deg apart). True dihedral: 180 - angle(t_a, t_b); true convexity: t_a .
d_b < 0, d_b the direction from x to the mean of b's samples. A curve's truth: the mean
dihedral and the majority convexity of its scored vertices (a tie: none, and the curve's
convexity is not scored: neither known nor right).
"""
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import corpus_quality as cq  # noqa: E402


def read_stl(path):
    """Triangles (T, 3, 3) of an ascii or binary STL."""
    data = open(path, "rb").read()
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if len(data) == 84 + 50 * n:
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                count=n, offset=84)
            return rec["v"].astype(np.float64)
    verts = [list(map(float, line.split()[1:4])) for line in data.decode("latin-1").splitlines()
             if line.strip().startswith("vertex")]
    return np.array(verts, dtype=np.float64).reshape(-1, 3, 3)


def orient_outward(tri):
    """The triangles wound consistently over each connected shell (breadth first over shared
    edges: a neighbour running the shared edge the same way is turned over), each shell then
    turned over whole when its signed volume is negative. Some corpus meshes (video_part) are
    not wound consistently as shipped."""
    _, inv = np.unique(np.round(tri.reshape(-1, 3), 9), axis=0, return_inverse=True)
    f = inv.reshape(-1, 3).copy()
    edges = {}
    for t, (a, b, c) in enumerate(f.tolist()):
        for u, v in ((a, b), (b, c), (c, a)):
            edges.setdefault((min(u, v), max(u, v)), []).append(t)
    flip = np.zeros(len(f), dtype=bool)
    shell = np.full(len(f), -1)
    directed = lambda t, u, v: any((f[t][k], f[t][(k + 1) % 3]) == (u, v) for k in range(3))
    for seed in range(len(f)):
        if shell[seed] >= 0:
            continue
        shell[seed], queue = seed, [seed]
        while queue:
            t = queue.pop()
            for k in range(3):
                u, v = f[t][k], f[t][(k + 1) % 3]
                if flip[t]:
                    u, v = v, u
                for o in edges[(min(u, v), max(u, v))]:
                    if shell[o] >= 0:
                        continue
                    shell[o] = seed
                    flip[o] = directed(o, u, v)  # runs it the same way: inconsistent
                    queue.append(o)
    out = tri.copy()
    out[flip] = out[flip][:, [0, 2, 1]]
    cross = np.cross(out[:, 1] - out[:, 0], out[:, 2] - out[:, 0])
    for sid in np.unique(shell):
        m = shell == sid
        if np.einsum("ij,ij->", out[m, 0], cross[m]) < 0:
            out[m] = out[m][:, [0, 2, 1]]
    return out


def oriented_samples(tri, s, rng):
    """Points on the triangles, area-weighted, 20 per s^2 (4M at most), with their outward unit
    normals."""
    tri = orient_outward(tri)
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    keep = area > 0
    tri, cross, area = tri[keep], cross[keep], area[keep]
    count = int(min(4e6, 20 * area.sum() / (s * s)))
    normal = cross / np.linalg.norm(cross, axis=1)[:, None]
    pick = rng.choice(len(tri), size=count, p=area / area.sum())
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tri[pick]
    points = t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])
    return points, normal[pick]


def read_obj_geometry(path):
    """Positions, side normals (V, 6; zeros unknown) and curves [(vertices, kind, dihedral, convexity)]."""
    V, vertex_comments, lines = cq.read_obj(path)
    normals = np.zeros((len(V), 6))
    for i, comments in vertex_comments.items():
        for w in comments:
            if w[0] == "sides":
                normals[i] = [float(x) for x in w[1:7]]
    curves = []
    for idx, kind, comments in lines:
        faces = [w for w in comments if w[0] == "faces"]  # faces A B dihedral D convexity
        curves.append([idx, kind, float(faces[0][4]), faces[0][5]] if faces else [idx, kind, None, None])
    return V, normals, curves


def side_truth(x, n, pts, nrm, idx):
    """Mean true normal of the samples idx near x facing like +-n, and their mean position; or None.
    Of such samples, those oriented as the one nearest x: the other sheet of a thin wall, within
    2 s too, faces the other way."""
    idx = np.asarray(idx)
    c = nrm[idx] @ n
    like = np.abs(c) > np.cos(np.radians(20))
    if like.sum() < 3:
        return None
    sel, c = idx[like], c[like]
    nearest = np.argmin(np.linalg.norm(pts[sel] - x, axis=1))
    sel = sel[np.sign(c) == np.sign(c[nearest])]
    t = nrm[sel].mean(axis=0)
    return t / np.linalg.norm(t), pts[sel].mean(axis=0)


def main(argv):
    opts, (exe, corpus) = cq.parse_args(argv, {"--parts": None, "--noise": "0,0.3", "--sampling": "uniform"}, 2,
                                        __doc__)
    parts = cq.corpus_parts(corpus, opts["--parts"])
    print("| part | noise | vertices scored | outward | normal error median (deg) | curves scored | "
          "convexity known | convexity right | dihedral error median (deg) |")
    print("|---|---|---|---|---|---|---|---|---|")
    totals = {}
    rng = np.random.default_rng(1)
    with tempfile.TemporaryDirectory() as tmp:
        cloud, gt, lines = (os.path.join(tmp, n) for n in ("cloud.ply", "gt.obj", "lines.obj"))
        for p in parts:
            mesh = os.path.join(corpus, p["name"] + ".stl")
            tri = read_stl(mesh)
            dense = {}  # by s (the same at every noise level: the clean cloud's): samples and their tree
            for noise in opts["--noise"].split(","):
                cq.run([exe, "sample", mesh, "-o", cloud, "--gt", gt, "--points", p["points"], "--noise", noise,
                        "--sampling", opts["--sampling"], "--seed", "1"])
                s = cq.gt_spacing(gt)
                cq.run([exe, "detect", cloud, "-o", lines, "--quiet"] + cq.detect_args(opts))
                if s not in dense:
                    pts, nrm = oriented_samples(tri, s, rng)
                    dense[s] = pts, nrm, cKDTree(pts)
                pts, nrm, tree = dense[s]
                V, N, curves = read_obj_geometry(lines)
                outward, errors, scored = [], [], {}
                for i in np.flatnonzero(np.abs(N).sum(axis=1) > 0):
                    idx = tree.query_ball_point(V[i], 2 * s)
                    if len(idx) < 6:
                        continue
                    a = side_truth(V[i], N[i, :3], pts, nrm, idx)
                    b = side_truth(V[i], N[i, 3:], pts, nrm, idx)
                    if a is None or b is None or a[0] @ b[0] > np.cos(np.radians(20)):
                        continue
                    for n, (t, _) in ((N[i, :3], a), (N[i, 3:], b)):
                        outward.append(n @ t > 0)
                        errors.append(np.degrees(np.arccos(min(1.0, abs(n @ t)))))
                    dihedral = 180 - np.degrees(np.arccos(np.clip(a[0] @ b[0], -1, 1)))
                    db = b[1] - V[i]
                    scored[i] = (dihedral, "convex" if a[0] @ db < 0 else "concave")
                n_curves = known = right = 0
                dihedral_errors = []
                for idx, kind, dihedral, convexity in curves:
                    truth = [scored[v] for v in idx if v in scored]
                    if kind != "sharp" or not truth:
                        continue
                    n_curves += 1
                    true_dihedral = np.mean([t[0] for t in truth])
                    votes = [t[1] for t in truth]
                    # A tie is no truth (max over a set of strings broke it by Python's hash
                    # seed: two runs of one binary differed by up to 0.011, lever at 0.3 s).
                    convex, concave = votes.count("convex"), votes.count("concave")
                    true_convexity = "convex" if convex > concave else "concave" if concave > convex else None
                    if dihedral is not None and np.isfinite(dihedral):
                        dihedral_errors.append(abs(dihedral - true_dihedral))
                    if convexity in ("convex", "concave") and true_convexity is not None:
                        known += 1
                        right += convexity == true_convexity
                row = (len(scored), np.mean(outward) if outward else float("nan"),
                       np.median(errors) if errors else float("nan"), n_curves,
                       known / n_curves if n_curves else float("nan"), right / known if known else float("nan"),
                       np.median(dihedral_errors) if dihedral_errors else float("nan"))
                totals.setdefault(noise, []).append(row)
                print(f"| {p['name']} | {noise} | {row[0]} | {cq.fmt(row[1])} | {cq.fmt(row[2], 2)} | {row[3]} | "
                      f"{cq.fmt(row[4])} | {cq.fmt(row[5])} | {cq.fmt(row[6], 2)} |", flush=True)
    for noise, rows in totals.items():
        m = [np.nanmean([r[k] for r in rows]) for k in range(7)]
        print(f"| **mean** | {noise} | {m[0]:.0f} | {cq.fmt(m[1])} | {cq.fmt(m[2], 2)} | {m[3]:.1f} | "
              f"{cq.fmt(m[4])} | {cq.fmt(m[5])} | {cq.fmt(m[6], 2)} |")


if __name__ == "__main__":
    main(sys.argv)
