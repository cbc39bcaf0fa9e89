// The evaluator's spatial index must give the exact nearest-segment distance, near or far.
#include "eval/segment_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sharplines::eval_detail {
namespace {

double brute_force(const std::vector<Segment>& segments, const Vec3& q) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) best = std::min(best, segment_distance2(s, q));
  return std::sqrt(best);
}

TEST(SegmentIndex, SegmentDistanceOfKnownCases) {
  const Segment s{{0, 0, 0}, {2, 0, 0}};
  EXPECT_DOUBLE_EQ(segment_distance2(s, {1, 3, 4}), 25.0);   // beside the middle
  EXPECT_DOUBLE_EQ(segment_distance2(s, {-3, 4, 0}), 25.0);  // beyond the start
  EXPECT_DOUBLE_EQ(segment_distance2(s, {5, 0, 4}), 25.0);   // beyond the end
  EXPECT_DOUBLE_EQ(segment_distance2(Segment{{1, 1, 1}, {0, 0, 0}}, {1, 1, 3}), 4.0);  // a point
}

TEST(SegmentIndex, MatchesBruteForceOnRandomSegmentsNearAndFar) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), signed_unit(-1.0, 1.0);
  std::vector<Segment> segments;
  for (int i = 0; i < 300; ++i) {
    const Vec3 a(unit(rng), unit(rng), unit(rng));
    // Mostly short segments, some long ones crossing many cells, some points.
    const double len = i % 10 == 0 ? 0.8 : i % 10 == 1 ? 0.0 : 0.05;
    segments.push_back({a, len * Vec3(signed_unit(rng), signed_unit(rng), signed_unit(rng)).normalized()});
  }
  const double tolerance = 0.02;
  SegmentIndex index(segments, tolerance, tolerance / 4);
  for (int i = 0; i < 3000; ++i) {
    // Near the segments, anywhere in a box three times the size, or very far off.
    const double spread = i % 3 == 0 ? 1.0 : i % 3 == 1 ? 3.0 : 1000.0;
    const Vec3 q = Vec3::Constant(0.5) + spread * Vec3(signed_unit(rng), signed_unit(rng), signed_unit(rng));
    const Segment& s = segments[std::size_t(i) % segments.size()];
    const Vec3 near = s.a + unit(rng) * s.d + 0.03 * Vec3(signed_unit(rng), signed_unit(rng), signed_unit(rng));
    for (const Vec3& p : {q, near}) EXPECT_NEAR(index.distance(p), brute_force(segments, p), 1e-12);
  }
}

TEST(SegmentIndex, EmptyIndexIsInfinitelyFar) {
  SegmentIndex index({}, 0.1, 0.025);
  EXPECT_TRUE(std::isinf(index.distance(Vec3::Zero())));
}

}  // namespace
}  // namespace sharplines::eval_detail
