// Triangle meshes: the input of `sharplines sample`, which turns a CAD part's mesh into a
// cloud with exact ground-truth curves.
#pragma once

#include "sharplines/types.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace sharplines {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into positions
};

// Reads a triangle mesh, the format chosen by extension (case-insensitive):
//   .off  OFF (also COFF / NOFF / STOFF variants: the first three numbers of a vertex line
//         are x y z); faces of any size;
//   .stl  binary when the size is exactly 84 + 50 n (n the count at byte 80), else ascii
//         (the word "solid" decides nothing: many binary files begin with it);
//   .obj  `v` and `f` lines; face corners v, v/vt, v//vn, v/vt/vn, negative indices
//         relative to the vertices read so far;
//   .ply  a vertex element (x y z) and a face element with a list `vertex_indices` or
//         `vertex_index` of any integer type; ascii and binary.
// Polygons are fan-triangulated from their first corner (exact for the convex faces CAD
// exporters write). Nothing is repaired here: see repair_mesh.
// Throws InputError(file, reason) for an unknown extension, an empty or truncated file, a
// non-finite coordinate, a face index out of range, a face of fewer than 3 corners, or a
// mesh without triangles.
TriangleMesh read_mesh(const std::filesystem::path& path);

}  // namespace sharplines
