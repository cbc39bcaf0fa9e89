"""Feature lines of a point cloud from Python, plotted with matplotlib. Notebook-style: each
`# %%` block is a cell (Jupyter, VS Code); as a script it writes the figure to a PNG.

    /usr/bin/python3 examples/python/detect_and_plot.py [CLOUD] [-o lines.png]

Without CLOUD it makes one: the analytic cube with noise of 0.3 s (s: the mean distance from
a point to its nearest neighbour). CI runs it against the installed package (tests/package).
"""
# %% Load a cloud, or make one with exact ground truth.
import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed; in a notebook, drop this line
import matplotlib.pyplot as plt
import numpy as np

import sharplines

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("cloud", nargs="?", help="point file (.ply .xyz .pcd .las ...); default: a noisy cube")
parser.add_argument("-o", "--output", default="lines.png", help="the figure (PNG)")
args = parser.parse_args()

truth = None
if args.cloud:
    points = sharplines.read_points(args.cloud)
else:
    shape = sharplines.generate("cube", noise=0.3, seed=7)
    points, truth = shape.points, shape.ground_truth
print(f"{len(points)} points")

# %% Detect: keyword parameters are the command line's options (sharplines.parameters()).
stages = []
result = sharplines.detect(points, progress=lambda stage, done, total: stages.append(stage) or True)
lines = result.lines
n = result.report["lines"]
print(f"{n['curves']} curves, {n['cycles']} cycles, {n['endpoints']} endpoints, {n['junctions']} junctions, "
      f"length {lines.length():.4g}; noise measured {result.report['measure']['noise_s']:.2f} s; "
      f"{result.report['timings']['total']:.2f} s")
if truth is not None:
    score = sharplines.evaluate(result, truth)
    print(f"against the ground truth: F1 {score['f1']:.3f}, chamfer {score['chamfer_s']:.2f} s")

# %% Plot: the points coloured by cluster (every 5th), the lines on top, sharp and border apart.
fig = plt.figure(figsize=(7, 7))
ax = fig.add_subplot(projection="3d")
sub = slice(None, None, 5)
ax.scatter(*points[sub].T, c=result.cluster[sub] % 20, cmap="tab20", s=0.5, alpha=0.3)
for curve, kind, closed in zip(lines, lines.kinds, lines.closed):
    if closed:
        curve = np.vstack([curve, curve[:1]])
    ax.plot(*curve.T, color="crimson" if kind == "sharp" else "royalblue", linewidth=2)
ax.set_title(f"{n['curves']} feature lines, {n['cycles']} cycles")
ax.set_box_aspect(np.ptp(points, axis=0))
ax.set_axis_off()
fig.savefig(args.output, dpi=100, bbox_inches="tight")
print(f"wrote {args.output}")
