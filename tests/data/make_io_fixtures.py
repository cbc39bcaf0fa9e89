#!/usr/bin/python3
"""Writes the small io fixtures of this folder (run once; the outputs are committed).

Every coordinate is exactly representable in float, so the tests compare exactly.
The points of every fixture (before any NaN row) are POINTS below.
"""
import struct

POINTS = [(0.5, -1.25, 2.0), (3.75, 0.0, -4.5), (-6.125, 7.5, 8.25)]


def ply_header(fmt, elements, comments=()):
    lines = ["ply", "format %s 1.0" % fmt]
    lines += ["comment " + c for c in comments]
    for name, count, props in elements:
        lines.append("element %s %d" % (name, count))
        lines += ["property " + p for p in props]
    lines.append("end_header")
    return ("\n".join(lines) + "\n").encode()


# Big-endian, float x y z among other properties in odd order, a list in the vertex
# element, and a face element after the vertices.
vprops = ["uchar red", "float z", "double quality", "float x", "ushort flags",
          "list uchar int extra", "float y", "int8 tag"]
out = ply_header("binary_big_endian", [("vertex", 3, vprops),
                                       ("face", 1, ["list uchar int vertex_indices"])],
                 ["odd property order, big endian"])
for i, (x, y, z) in enumerate(POINTS):
    out += struct.pack(">Bfdf H", 10 + i, z, 0.25 * i, x, 1000 + i)
    out += struct.pack(">B", i) + struct.pack(">%di" % i, *range(i))  # list of i ints
    out += struct.pack(">fb", y, -i)
out += struct.pack(">B3i", 3, 0, 1, 2)
open("be_float_odd.ply", "wb").write(out)

# Little-endian doubles with a large offset (precision beyond float).
big = [(1e6 + x, 2e6 + y, -3e6 + z) for (x, y, z) in POINTS]
out = ply_header("binary_little_endian", [("vertex", 3, ["double x", "double y", "double z"])])
for p in big:
    out += struct.pack("<3d", *p)
open("double_le.ply", "wb").write(out)

# Little-endian, a face element (with lists) and an edge element BEFORE the vertices.
out = ply_header("binary_little_endian",
                 [("face", 2, ["list uchar int vertex_indices", "float area"]),
                  ("edge", 1, ["int vertex1", "int vertex2"]),
                  ("vertex", 3, ["float x", "float y", "float z", "uchar sharp"])])
out += struct.pack("<B3if", 3, 0, 1, 2, 1.5) + struct.pack("<B4if", 4, 0, 1, 2, 0, 2.5)
out += struct.pack("<2i", 0, 1)
for i, p in enumerate(POINTS):
    out += struct.pack("<3fB", *p, i % 2)
open("face_before_le.ply", "wb").write(out)

# ascii with CRLF line ends, comments, obj_info, a face element after the vertices.
text = ("ply\r\nformat ascii 1.0\r\ncomment hand written\r\nobj_info from a scanner\r\n"
        "element vertex 3\r\nproperty float32 y\r\nproperty float32 x\r\nproperty uint8 sharp\r\n"
        "property float32 z\r\nelement face 1\r\nproperty list uint8 int32 vertex_indices\r\n"
        "end_header\r\n")
for i, (x, y, z) in enumerate(POINTS):
    text += "%r %r %d %r\r\n" % (y, x, i % 2, z)
text += "3 0 1 2\r\n"
open("ascii_face_after.ply", "w", newline="").write(text)

# ascii PCD with an rgb field and an intensity field.
pcd = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS rgb x y z intensity\n"
       "SIZE 4 4 4 4 4\nTYPE F F F F F\nCOUNT 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n")
for i, (x, y, z) in enumerate(POINTS):
    pcd += "4.808e+06 %r %r %r %d\n" % (x, y, z, 100 + i)
open("ascii.pcd", "w").write(pcd)

# binary PCD: double x y z, a normal triple (COUNT 3), a uint16 label.
pcd = ("VERSION .7\nFIELDS normal x y z label\nSIZE 4 8 8 8 2\nTYPE F F F F U\n"
       "COUNT 3 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n").encode()
for i, p in enumerate(POINTS):
    pcd += struct.pack("<3f3dH", 0.0, 0.0, 1.0, *p, 7 + i)
open("binary.pcd", "wb").write(pcd)

# csv with a header naming the columns in another order, and an extra column.
csv = "id,Z,\"x\",y,label\n"
for i, (x, y, z) in enumerate(POINTS):
    csv += "%d,%r,%r,%r,a%d\n" % (i, z, x, y, i)
open("header.csv", "w").write(csv)
