// After the method: the feature lines fitted with the primitives a CAD system understands
// (issue 24). Each curve between two junctions, and each closed loop, becomes a chain of
// line segments, circular arcs (or one full circle) and cubic B-splines, within a tolerance,
// with as few primitives as it allows; the end points of the primitives are shared.
#pragma once

#include "sharplines/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sharplines {

struct FitParams {
  // Largest distance allowed from a polyline vertex to the primitive that stands for it, in
  // the unit of the curves. Must be > 0; fit_tolerance() gives the default.
  double tolerance = 0.0;
  // Control points a spline may have at most (a spline needing more is split in two).
  int max_spline_controls = 64;
  // Move each junction of 3 or more curves to the least-squares meeting point of the lines
  // its curves make beyond 3 tolerances from it, dropping their vertices nearer than that.
  bool relocate_junctions = true;
};

enum class PrimitiveKind : std::uint8_t { line = 0, arc = 1, circle = 2, spline = 3 };

const char* to_string(PrimitiveKind kind);

// One primitive of a fitted curve. start and end index FitResult::points (a circle has
// start == end, a point on it). Arcs and circles: centre, unit normal, radius; an arc runs
// counter-clockwise around `normal` (right hand) from start to end over `sweep` radians,
// 0 < sweep < 2 pi. Splines: clamped B-spline of `degree` with `controls` (the first and
// last are the end points exactly) and the full knot vector `knots` (controls + degree + 1
// values, from 0 to 1).
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::line;
  std::uint32_t start = 0, end = 0;
  Vec3 centre = Vec3::Zero(), normal = Vec3::UnitZ();
  double radius = 0.0, sweep = 0.0;
  int degree = 3;
  std::vector<Vec3> controls;
  std::vector<double> knots;
  std::size_t first_vertex = 0, last_vertex = 0;  // the part of the chain it covers
  double max_deviation = 0.0, rms_deviation = 0.0;  // of those polyline vertices from it
};

// One curve between two junctions (or one closed loop): its primitives in order, each
// starting where the previous ends (a closed curve's last ends where the first starts).
struct FittedCurve {
  CurveKind kind = CurveKind::sharp;
  bool closed = false;
  std::size_t source = 0;       // index of the input curve it comes from
  std::size_t vertices = 0;     // polyline vertices it stands for
  std::vector<Primitive> primitives;
  double max_deviation = 0.0, rms_deviation = 0.0;  // over all its polyline vertices
};

struct FitResult {
  std::vector<Vec3> points;  // the shared end points: junctions first, then breaks between primitives
  std::size_t junctions = 0; // points[0 .. junctions) are the junctions and free ends of the network
  std::vector<FittedCurve> curves;
  double tolerance = 0.0;
  double seconds = 0.0;

  std::size_t primitive_count() const;
  std::size_t primitive_count(PrimitiveKind kind) const;
};

// The default tolerance, and the rule behind it (README, "CAD exchange"): detect's lines lie
// within about 3 s of the true edges (Hausdorff 3.1 s on the cube; eval), noise adds to it,
// so a primitive may leave the polyline by 3 s + 2 noise. With only a line file: 3 s when
// it records its spacing s, else twice the median length of its polyline segments (detect
// places vertices about 1.7 s apart: about 3.4 s).
//
// Inputs:  curves  the lines (their spacing, their segment lengths)
//          s       the cloud's spacing (Report::measure.s), 0 when unknown
//          noise   the measured noise (Report::measure.noise), in the same unit
// Output:  the tolerance, > 0 unless s = 0 and the curves have no segment of non-zero length
double fit_tolerance(const Curves& curves, double s = 0.0, double noise = 0.0);

// Fits the curve network. Curves are first split at every vertex where other than two
// curve segments meet (junctions and free ends: vertices of degree != 2 over all the curves,
// vertices at the same position being one vertex); a closed curve through a junction
// becomes an open one from it. Junctions of 3 or more curves are moved to where their curves'
// lines meet (FitParams::relocate_junctions). Each piece is then covered greedily, from its
// start, by the line or arc that reaches furthest within the tolerance (a line when both
// reach as far; greedy reach gives the fewest primitives when any part of a piece that fits
// also fits); a closed loop within the tolerance of one circle is that circle (else the
// loop's cover from the best of a few starts); runs of primitives that one cubic spline
// covers with fewer free points (line 1, arc 2, spline its controls less one) become that
// spline. An arc or spline must also follow the polyline between its vertices (no bulge, no
// long way round). Primitives end at polyline vertices (or moved junctions), so junctions are
// one point for all the curves that meet there. Deterministic (one thread).
//
// Inputs:  curves  lines as from detect or a line file (ambiguous curves included as any other)
//          params  tolerance > 0
// Output:  the fitted network, in the order of the input curves
// Throws std::invalid_argument when params.tolerance is not > 0 or a vertex index is out of range.
FitResult fit_curves(const Curves& curves, const FitParams& params);


// Point at parameter t in [0, 1] along the primitive (arc length for lines, angle for arcs
// and circles, the spline's parameter).
Vec3 point_at(const Primitive& primitive, const std::vector<Vec3>& points, double t);

// The fitted network drawn as polylines (for line files, `eval` and `render`): each primitive
// cut into pieces no longer than `step` (arcs and circles also into at most 5 degree steps),
// the shared points shared; closed curves stay closed. Spacing copied from `spacing`.
Curves sample_fit(const FitResult& result, double step, double spacing = 0.0);

// The fitted network as JSON: tolerance, counts per kind, and per curve its primitive kinds,
// deviations and every primitive's parameters (the --fit-report file). With spacing s > 0,
// also the tolerance and the largest deviation in s (tolerance_s, max_deviation_s).
std::string fit_report_json(const FitResult& result, int indent = 2, double spacing = 0.0);

}  // namespace sharplines
