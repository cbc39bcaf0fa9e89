#!/usr/bin/python3
"""Tessellates a CAD file (STEP, BREP, IGES) into a binary STL with gmsh's OpenCASCADE kernel.

    corpus_mesh.py IN OUT.stl [--size FRACTION] [--curvature N]

--size: the largest triangle edge, as a fraction of the bounding box diagonal (default 0.03).
--curvature: triangles per 2 pi of curvature (default 24: facet normals 15 degrees apart on a
full circle, so the facets of a fillet or cylinder fall between the ambiguous and the sharp angle,
10 and 30 degrees, and never count as sharp; 36 took Pump_Nut 92 s and 123k triangles, 24 takes
16 s and 56k). Deterministic: one thread, fixed algorithm.
"""
import math
import sys

import gmsh


def main(argv):
    args = [a for a in argv[1:]]
    size, curvature = 0.03, 24
    if "--size" in args:
        i = args.index("--size"); size = float(args[i + 1]); del args[i:i + 2]
    if "--curvature" in args:
        i = args.index("--curvature"); curvature = int(args[i + 1]); del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    src, dst = args
    gmsh.initialize(["corpus_mesh", "-nt", "1"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.model.occ.importShapes(src)
        gmsh.model.occ.synchronize()
        x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
        diag = math.dist((x0, y0, z0), (x1, y1, z1))
        gmsh.option.setNumber("Mesh.MeshSizeMax", size * diag)
        gmsh.option.setNumber("Mesh.MeshSizeMin", 0)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", curvature)
        gmsh.option.setNumber("Mesh.Algorithm", 6)  # Frontal-Delaunay: well-shaped triangles
        gmsh.option.setNumber("Mesh.Binary", 1)
        gmsh.option.setNumber("Mesh.StlOneSolidPerSurface", 0)
        gmsh.model.mesh.generate(2)
        gmsh.write(dst)
    finally:
        gmsh.finalize()


if __name__ == "__main__":
    main(sys.argv)
