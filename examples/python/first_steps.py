import numpy as np
import sharplines

# Any (N, 3) array: sharplines.read_points("scan.ply"), np.loadtxt("scan.xyz"), Open3D's
# np.asarray(cloud.points), trimesh's mesh.vertices. Here the paper's cube, with exact edges.
cube = sharplines.generate("cube")
r = sharplines.detect(cube.points, dmax=5)     # keywords: the command line's options, --dmax 5
print(r)                                       # Detection(12 curves, 5 cycles, 0 endpoints, 15206 points)
for curve, kind, closed in zip(r.lines, r.lines.kinds, r.lines.closed):
    print(kind, "closed" if closed else "open", curve.shape)  # each curve an (M, 3) array
print(np.bincount(r.cluster).max(), r.normals.shape)  # per point, in the input's order
print(r.report["measure"]["noise_s"], sharplines.evaluate(r, cube.ground_truth)["f1"])
r.lines.write("cube_lines.ply")                # the bytes `sharplines detect -o cube_lines.ply` writes
