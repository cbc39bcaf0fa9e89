// The few data types passed between the parts of sharplines.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace sharplines {

using Vec3 = Eigen::Vector3d;

// Points as read from a file, in double so that scans with large offsets keep precision.
struct PointCloud {
  std::vector<Vec3> points;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

// Working coordinates of the pipeline: the cloud re-centred on its bounding-box centre, in
// float (half the memory; precision is relative to the part's size once the offset is gone).
// A point of the input is origin + p[i].
struct WorkingPoints {
  std::vector<Eigen::Vector3f> p;
  Vec3 origin = Vec3::Zero();
  // When the points are a subset of a larger cloud (restrict_step1 sets it): that cloud's
  // bounding box; else empty (lo > hi), and the box of p itself stands for it. A subset of
  // points in Morton order is still in the order of the larger box's grid, not of its own
  // (one stray point left out shrinks the box): the Morton range searches use this box
  // (src/pipeline/spatial_order.hpp).
  Eigen::Vector3f whole_lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f whole_hi = Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity());

  std::size_t size() const { return p.size(); }
  bool has_whole_box() const { return (whole_lo.array() <= whole_hi.array()).all(); }
  static WorkingPoints from(const PointCloud& cloud);
};

// Compressed per-point neighbour lists (CSR): the neighbours of point i are
// indices[offsets[i] .. offsets[i+1]). Used for k nearest neighbours and for rings.
// Offsets are 32-bit (4 bytes a point less at step 1's memory peak, for each of the rings
// and the adjacency): at most 2^32 - 1 entries in all, which every builder checks
// (adjacency_offset). Rings and adjacency hold ~6 and ~7 entries a point, so the limit is
// far above --max-points; k nearest neighbours need n k below it.
struct Adjacency {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> indices;

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const std::uint32_t> operator[](std::size_t i) const {
    return {indices.data() + offsets[i], indices.data() + offsets[i + 1]};
  }
};

// `entries` as an Adjacency offset; throws std::length_error when it does not fit.
std::uint32_t adjacency_offset(std::uint64_t entries);

// What kind of feature a line follows: a sharp crease, the border of an open scan, or (in
// ground truth only) a shallow crease that scoring neither rewards nor penalises: a mesh
// edge between --ambiguous-angle and --sharp-angle (`sharplines sample`).
enum class CurveKind : std::uint8_t { sharp = 0, border = 1, ambiguous = 2 };

const char* to_string(CurveKind kind);

// A set of polylines over shared vertices, as written to and read from line files.
// A closed curve lists its first vertex once; `closed` says the last joins the first.
struct Curve {
  std::vector<std::uint32_t> vertices;
  bool closed = false;
  CurveKind kind = CurveKind::sharp;
};

// What a surface fitter needs next about a curve (issue 20): the two faces it separates and
// how they meet there, from the localisation's fits (localise.hpp, curve_geometry.hpp).
enum class Convexity : std::uint8_t { unknown = 0, convex = 1, concave = 2 };

const char* to_string(Convexity c);

struct CurveGeometry {
  // The two faces: cluster ids of the detection's per-point labels (PointLabels, --labels'
  // `cluster`), face_a < face_b; -1 where not known (a border curve has face_a only).
  std::int32_t face_a = -1, face_b = -1;
  // Mean angle between the two faces as they leave the line, over its vertices: 90 at a
  // cube's edge, 180 where they are flat; NaN where not known. 180 minus it is the angle
  // between their normals, the measure of --sharp-angle.
  double dihedral_deg = std::numeric_limits<double>::quiet_NaN();
  // Convex: the faces meet at an outside edge (a cube's); concave: an inside one (the inner
  // edge of an L). By the outward normals (see side_normal_a): unknown where not oriented.
  Convexity convexity = Convexity::unknown;
};

struct Curves {
  std::vector<Vec3> positions;
  std::vector<Curve> curves;
  // Empty, or one per curve: the faces each separates (detect fills it when the
  // localisation runs; files keep it; code that makes or edits curves may leave it empty).
  std::vector<CurveGeometry> geometry;
  // Empty, or one per position: the unit normal of the surface of face_a (face_b) of the
  // vertex's curve, at the vertex, oriented outward (away from the part: consistently over
  // each connected set of faces, turned so that the faces' flux is positive, as a closed
  // surface's outward normals make it); zero where not known: junctions (their curves'
  // faces differ), border curves' face_b, vertices whose faces could not be fitted.
  std::vector<Vec3> side_normal_a, side_normal_b;
  // s (mean nearest-neighbour distance) of the cloud the curves belong to; 0: unknown. Ground-truth
  // files record it so the evaluator can pick its tolerance.
  double spacing = 0.0;

  // Total length of all curves (closing segments included), or of those of one kind.
  double length() const;
  double length(CurveKind kind) const;
  double length_of(std::size_t curve) const;  // one curve's
  // Number of line segments (closing segments included).
  std::size_t segment_count() const;
};

}  // namespace sharplines
