#include "sharplines/types.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace sharplines {

const char* to_string(CurveKind kind) {
  switch (kind) {
    case CurveKind::border: return "border";
    case CurveKind::ambiguous: return "ambiguous";
    case CurveKind::sharp: break;
  }
  return "sharp";
}

const char* to_string(Convexity c) {
  switch (c) {
    case Convexity::convex: return "convex";
    case Convexity::concave: return "concave";
    case Convexity::unknown: break;
  }
  return "unknown";
}

std::uint32_t adjacency_offset(std::uint64_t entries) {
  if (entries > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("neighbour lists: " + std::to_string(entries) + " entries, above the 2^32 - 1 an Adjacency holds");
  return static_cast<std::uint32_t>(entries);
}

WorkingPoints WorkingPoints::from(const PointCloud& cloud) {
  WorkingPoints w;
  if (cloud.empty()) return w;
  Vec3 lo = cloud.points[0], hi = cloud.points[0];
  for (const Vec3& q : cloud.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  w.origin = 0.5 * (lo + hi);
  w.p.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) w.p[i] = (cloud.points[i] - w.origin).cast<float>();
  return w;
}

namespace {

double curve_length(const std::vector<Vec3>& positions, const Curve& c) {
  double total = 0.0;
  for (std::size_t i = 1; i < c.vertices.size(); ++i)
    total += (positions[c.vertices[i]] - positions[c.vertices[i - 1]]).norm();
  if (c.closed && c.vertices.size() > 2) total += (positions[c.vertices.front()] - positions[c.vertices.back()]).norm();
  return total;
}

}  // namespace

double Curves::length_of(std::size_t curve) const { return curve_length(positions, curves.at(curve)); }

double Curves::length() const {
  double total = 0.0;
  for (const Curve& c : curves) total += curve_length(positions, c);
  return total;
}

double Curves::length(CurveKind kind) const {
  double total = 0.0;
  for (const Curve& c : curves)
    if (c.kind == kind) total += curve_length(positions, c);
  return total;
}

std::size_t Curves::segment_count() const {
  std::size_t n = 0;
  for (const Curve& c : curves) {
    if (c.vertices.size() >= 2) n += c.vertices.size() - 1;
    if (c.closed && c.vertices.size() > 2) ++n;
  }
  return n;
}

}  // namespace sharplines
