#!/usr/bin/python3
"""Peer: Open3D's estimate_normals with KNN 20, on all cores (Debian python3-open3d).

    /usr/bin/python3 bench/peers/open3d_normals.py CLOUD.ply [--k K]

Reads the binary PLY with Open3D (not timed), then times only estimate_normals, which
builds its own k-d tree. Prints: seconds S points N. Run it with Debian's /usr/bin/python3:
the Debian package installs open3d for that interpreter only.
"""
import sys
import time

import numpy as np
import open3d as o3d


def main():
    if len(sys.argv) < 2:
        print("usage: open3d_normals.py CLOUD.ply [--k K]", file=sys.stderr)
        return 2
    k = 20
    if "--k" in sys.argv:
        k = int(sys.argv[sys.argv.index("--k") + 1])
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    pcd = o3d.io.read_point_cloud(sys.argv[1])
    n = len(pcd.points)
    if n == 0:
        print("open3d_normals: no points read from " + sys.argv[1], file=sys.stderr)
        return 1
    # Centred on the bounding box, as the other programs do (not timed).
    pts = np.asarray(pcd.points)
    pcd.points = o3d.utility.Vector3dVector(pts - 0.5 * (pts.min(axis=0) + pts.max(axis=0)))
    t0 = time.perf_counter()
    pcd.estimate_normals(search_param=o3d.geometry.KDTreeSearchParamKNN(knn=k))
    s = time.perf_counter() - t0
    check = float(np.abs(np.asarray(pcd.normals)[:, 2]).mean())
    print("seconds %.6f points %d check %.3f" % (s, n, check))
    return 0


if __name__ == "__main__":
    sys.exit(main())
