// The borders of what a scanner saw that no mesh edge makes: where an occlusion shadow, a
// grazing silhouette on a curved face or the end of a view's raster cuts a face (internal to
// src/synth, used by scan_mesh).
#pragma once

#include "sharplines/mesh.hpp"
#include "sharplines/types.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace sharplines::synth_detail {

// Adds to `gt` (the creases and mesh boundary already restricted to what the views saw) the
// borders of the seen surface inside faces. The seen surface is each view's range image
// meshed: `pixels` are triangles of three `returns` (clean positions) adjacent in one view's
// raster, which scan_mesh keeps where no edge spans a silhouette's depth jump. The mesh is
// sampled densely by area (about 6 samples per s^2); a sample is seen when it lies in such a
// triangle (on its plane, within 0.5 s); a seen sample with an unseen sample of the same face
// (no crease of `crease_angle_deg` or more between them) within 0.75 s is on the border,
// placed halfway between the two. Border samples within 4 s of a curve of `gt` are left to
// it; the rest are linked to neighbours within 3 s by a minimum spanning forest and written
// as its chains (spurs under 1.5 s dropped), as border, or ambiguous when the piece spans
// less than 4 s (a hole that small is below what a detector can be asked to outline).
//
// Returns the length added as border. `area` is the mesh's.
double add_shadow_borders(const TriangleMesh& mesh, double area, std::span<const Vec3> triangle_normal,
                          std::span<const Vec3> returns, std::span<const std::array<std::uint32_t, 3>> pixels,
                          double spacing, double crease_angle_deg, std::uint64_t seed, Curves& gt);

}  // namespace sharplines::synth_detail
