#include "sharplines/smooth.hpp"

#include "pipeline/points_within.hpp"
#include "pipeline/taubin.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sharplines {

namespace detail {

// One umbrella step on the degree-2 vertices that are not fixed (Jacobi: all from old positions).
static void umbrella_step(ClusterGraph& g, const std::vector<std::uint8_t>& fixed, double factor,
                   std::vector<Vec3>& next) {
  next = g.position;
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    if (g.degree(v) != 2 || fixed[v]) continue;
    const Vec3 mean = 0.5 * (g.position[g.neighbours[v][0]] + g.position[g.neighbours[v][1]]);
    next[v] += factor * (mean - g.position[v]);
  }
  g.position.swap(next);
}

void taubin(ClusterGraph& g, const std::vector<std::uint8_t>& fixed, double lambda, double mu, int iterations) {
  std::vector<Vec3> next;
  for (int it = 0; it < iterations; ++it) {
    umbrella_step(g, fixed, lambda, next);
    umbrella_step(g, fixed, mu, next);
  }
}

}  // namespace detail

namespace {

using detail::taubin;

struct Plane {
  Vec3 normal;
  double offset;  // normal . x = offset
};

Plane fit_plane(const WorkingPoints& pts, const std::vector<std::uint32_t>& ids) {
  Vec3 centre = Vec3::Zero();
  for (std::uint32_t i : ids) centre += pts.p[i].cast<double>();
  centre /= static_cast<double>(ids.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::uint32_t i : ids) {
    const Vec3 q = pts.p[i].cast<double>() - centre;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Vec3 n = eig.eigenvectors().col(0);  // smallest eigenvalue first
  return {n, n.dot(centre)};
}

}  // namespace

LineGraph smooth_taubin(const LineGraph& lines, double lambda, double mu, int iterations) {
  LineGraph g = lines;
  taubin(g, std::vector<std::uint8_t>(g.vertex_count(), 0), lambda, mu, iterations);
  return g;
}

LineGraph smooth_snap(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                         const Clustering& clustering, double spacing, const SmoothParams& params,
                         SnapStats* stats) {
  if (clustering.label.size() != points.size() || all.vertex_count() != clustering.count())
    throw std::invalid_argument("smooth_snap: G_all, points and clustering do not match");
  SnapStats local;
  SnapStats& st = stats ? *stats : local;
  st = SnapStats{};
  LineGraph g = lines;
  std::vector<std::uint8_t> fixed(g.vertex_count(), 0);
  if (!(spacing > 0.0) || points.size() == 0) {
    taubin(g, fixed, params.lambda, params.mu, params.iterations);
    st.fell_back = g.vertex_count();
    return g;
  }
  const double radius = params.radius * spacing, max_move = params.max_move * spacing;
  const double min_sin = std::sin(params.min_angle_deg * std::numbers::pi / 180.0);

  // Points within the radius of a vertex (points_within.hpp); the members are sorted before use.
  const detail::PointsWithin near(points, radius);
  std::vector<std::pair<std::uint32_t, float>> found;
  std::vector<std::int32_t> slot(all.vertex_count(), -1);  // candidate index of a large cluster
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<std::uint32_t> candidates, order;
  std::vector<Vec3> target(g.vertex_count());
  std::vector<std::uint8_t> snapped(g.vertex_count(), 0);

  for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
    const std::int32_t c = g.cluster[v];
    const bool junction = g.degree(v) >= 3;
    if (c < 0 || static_cast<std::size_t>(c) >= all.vertex_count() || all.large[static_cast<std::size_t>(c)]) {
      if (junction) fixed[v] = 1;
      else ++st.fell_back;
      continue;
    }
    // Large clusters beside c: adjacent to it, or to a small cluster adjacent to it (a
    // small cluster on one side of a crease often touches only the face on its side).
    candidates.clear();
    auto add_candidate = [&](std::uint32_t w) {
      if (all.large[w] && slot[w] < 0) slot[w] = 0, candidates.push_back(w);
    };
    for (std::uint32_t w : all.neighbours[static_cast<std::size_t>(c)]) {
      add_candidate(w);
      if (params.second_ring && !all.large[w])
        for (std::uint32_t x : all.neighbours[w]) add_candidate(x);
    }
    std::sort(candidates.begin(), candidates.end());
    for (std::uint32_t k = 0; k < candidates.size(); ++k) slot[candidates[k]] = static_cast<std::int32_t>(k);
    members.assign(candidates.size(), {});
    const Eigen::Vector3f q = g.position[v].cast<float>();
    near.find(q, found);
    for (const auto& [i, d2] : found) {
      const std::int32_t s = slot[static_cast<std::size_t>(clustering.label[i])];
      if (s >= 0) members[static_cast<std::size_t>(s)].push_back(i);
    }
    for (std::uint32_t w : candidates) slot[w] = -1;
    order.clear();
    for (std::uint32_t k = 0; k < candidates.size(); ++k)
      if (members[k].size() >= static_cast<std::size_t>(std::max(params.min_points, 3))) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return members[a].size() > members[b].size();  // candidates are in id order: ties stay by id
    });
    const std::size_t planes = junction ? 3 : 2;
    bool ok = order.size() >= planes;
    Vec3 x = g.position[v];
    if (ok) {
      for (std::uint32_t k : order) std::sort(members[k].begin(), members[k].end());  // sums in a fixed order
      Eigen::Matrix<double, 3, Eigen::Dynamic> N(3, static_cast<Eigen::Index>(planes));
      Eigen::VectorXd off(static_cast<Eigen::Index>(planes));
      for (std::size_t k = 0; k < planes; ++k) {
        const Plane pl = fit_plane(points, members[order[k]]);
        N.col(static_cast<Eigen::Index>(k)) = pl.normal;
        off[static_cast<Eigen::Index>(k)] = pl.offset;
      }
      for (std::size_t a = 0; a < planes && ok; ++a)
        for (std::size_t b = a + 1; b < planes && ok; ++b)
          ok = N.col(static_cast<Eigen::Index>(a)).cross(N.col(static_cast<Eigen::Index>(b))).norm() >= min_sin;
      if (ok && planes == 3) {
        const Eigen::Matrix3d M = N;
        ok = std::abs(M.determinant()) >= min_sin * min_sin;
        if (ok) x = M.transpose().fullPivLu().solve(Vec3(off));
      } else if (ok) {
        // Closest point of {N^T x = off} to v: x = v - N (N^T N)^-1 (N^T v - off).
        const Eigen::Matrix2d gram = N.transpose() * N;
        const Eigen::Vector2d lambda = gram.ldlt().solve(N.transpose() * g.position[v] - off);
        x = g.position[v] - N * lambda;
      }
      ok = ok && (x - g.position[v]).norm() <= max_move;
    }
    if (ok) {
      target[v] = x;
      fixed[v] = snapped[v] = 1;
      ++st.snapped;
    } else if (junction) {
      fixed[v] = 1;
    } else {
      ++st.fell_back;
    }
  }
  for (std::uint32_t v = 0; v < g.vertex_count(); ++v)
    if (snapped[v]) g.position[v] = target[v];
  taubin(g, fixed, params.lambda, params.mu, params.iterations);
  taubin(g, std::vector<std::uint8_t>(g.vertex_count(), 0), params.lambda, params.mu, params.light_iterations);
  return g;
}

}  // namespace sharplines
