#include "sharplines/ring.hpp"

#include "sharplines/normals.hpp"
#include "sharplines/sheets.hpp"

#include "pipeline/ring_scratch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sharplines {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

enum : std::uint8_t { interior = 0, vertex = 1, member = 2 };

}  // namespace

// Tolerance (why it is sound): the inputs are floats, so every position is only known to
// within `tolerance` (a few half-ulps). Moving q by e moves its image w = q/|q|^2 by at
// most e/|q|^2 = e |w|^2; that is t_w below. An image nearer a hull line than its own t
// plus the line's endpoints' t is on that line for some input within float noise of the
// given one: the points are co-circular up to rounding, and every ring we may return is
// exact for a perturbation of the input the floats cannot tell apart. The hull itself is
// computed in double from the float differences, so its own rounding (1e-16 relative) sits
// far below t; the 1e-12 relative floor only covers exact (tolerance 0) input.
void delaunay_ring_of_origin(std::span<const Eigen::Vector2d> q, double tolerance,
                             std::vector<std::uint32_t>& ring, RingScratch& s) {
  ring.clear();
  const auto m = static_cast<std::uint32_t>(q.size());
  s.r2.resize(m);
  double r2max = 0.0;
  for (std::uint32_t j = 0; j < m; ++j) {
    s.r2[j] = q[j].squaredNorm();
    r2max = std::max(r2max, s.r2[j]);
  }
  const double dup = std::max(4.0 * tolerance, 1e-12 * std::sqrt(r2max));
  bool duplicates = false;
  for (std::uint32_t j = 0; j < m; ++j) duplicates |= s.r2[j] <= dup * dup;

  // Images (the origin last), their tolerances and their positions in q. Written at a
  // running count into buffers sized once (no push_back's capacity test per image).
  s.w.resize(m + 1);
  s.tol.resize(m + 1);
  s.order.resize(m);
  const auto invert = [&](std::uint32_t j, std::uint32_t at) {
    const Eigen::Vector2d w = q[j] / s.r2[j];
    s.w[at] = w;
    s.tol[at] = tolerance / s.r2[j] + 1e-12 * std::sqrt(w.squaredNorm());
    s.order[at] = j;
  };
  std::uint32_t images = 0;
  if (!duplicates) {  // nearly always: every point inverted, two at a time
    std::uint32_t j = 0;
#if defined(__SSE2__)
    // The same operations as invert's, lane by lane (x^2 + y^2 as squaredNorm sums it):
    // the divisions and roots in pairs. 1M cube, 1 thread, perf: this loop was 8% of the
    // function's samples.
    const __m128d tol_v = _mm_set1_pd(tolerance), floor_v = _mm_set1_pd(1e-12);
    for (; j + 2 <= m; j += 2) {
      const __m128d a = _mm_loadu_pd(q[j].data()), b = _mm_loadu_pd(q[j + 1].data());
      const __m128d x = _mm_unpacklo_pd(a, b), y = _mm_unpackhi_pd(a, b), r2 = _mm_loadu_pd(s.r2.data() + j);
      const __m128d wx = _mm_div_pd(x, r2), wy = _mm_div_pd(y, r2);
      const __m128d w_norm = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(wx, wx), _mm_mul_pd(wy, wy)));
      _mm_storeu_pd(s.tol.data() + j, _mm_add_pd(_mm_div_pd(tol_v, r2), _mm_mul_pd(floor_v, w_norm)));
      _mm_storeu_pd(s.w[j].data(), _mm_unpacklo_pd(wx, wy));
      _mm_storeu_pd(s.w[j + 1].data(), _mm_unpackhi_pd(wx, wy));
      s.order[j] = j;
      s.order[j + 1] = j + 1;
    }
#endif
    for (; j < m; ++j) invert(j, j);
    images = m;
  } else {
    for (std::uint32_t j = 0; j < m; ++j) {
      if (s.r2[j] <= dup * dup) {
        ring.push_back(j);  // a duplicate of p: a neighbour, but not inverted
        continue;
      }
      invert(j, images++);
    }
  }
  if (images == 0) return;
  const std::uint32_t origin = images;
  s.w[origin] = Eigen::Vector2d(0.0, 0.0);
  s.tol[origin] = 0.0;
  const std::uint32_t n = images + 1;

  // Strict convex hull (Andrew's monotone chain), near-collinear middle points dropped.
  // Sorted by (x, y, index): by (x, index) first, each image placed at its rank, counted
  // without a branch (a few dozen images: n^2 compares cost less than the mispredicted
  // shifts of an insertion sort), then each run of equal x (rare) by (y, index).
  std::vector<std::uint32_t>& idx = s.sorted;
  std::vector<double>& xs = s.xs;
  // xs padded to an even count with +inf, below and equal to no image (all finite).
  const std::uint32_t padded = (n + 1) & ~1u;
  xs.resize(padded);
  for (std::uint32_t j = 0; j < n; ++j) xs[j] = s.w[j].x();
  for (std::uint32_t j = n; j < padded; ++j) xs[j] = std::numeric_limits<double>::infinity();
  idx.resize(n);
  bool ties = false;
  for (std::uint32_t j = 0; j < n; ++j) {
    const double x = xs[j];
    // Those before j in (x, index) order: the ones below it by x, and of those equal to it
    // (rare: then ties) the ones of lower index. Both counted over all i first, two at a
    // time, without the index test (SSE2 has no 64-bit integer compare for it): with the
    // buffers below written by index, 100k cube, this function 9.8k -> 8.5k instructions a
    // point (callgrind), the ranks most of it.
    std::uint32_t below = 0, equal = 0;
#if defined(__SSE2__)
    {
      const __m128d xv = _mm_set1_pd(x);
      __m128i lt = _mm_setzero_si128(), eq = _mm_setzero_si128();
      for (std::uint32_t i = 0; i < padded; i += 2) {
        const __m128d v = _mm_loadu_pd(xs.data() + i);
        lt = _mm_sub_epi64(lt, _mm_castpd_si128(_mm_cmplt_pd(v, xv)));  // a true lane is -1
        eq = _mm_sub_epi64(eq, _mm_castpd_si128(_mm_cmpeq_pd(v, xv)));
      }
      alignas(16) std::uint64_t l[2], e[2];
      _mm_store_si128(reinterpret_cast<__m128i*>(l), lt);
      _mm_store_si128(reinterpret_cast<__m128i*>(e), eq);
      below = static_cast<std::uint32_t>(l[0] + l[1]);
      equal = static_cast<std::uint32_t>(e[0] + e[1]);
    }
#else
    for (std::uint32_t i = 0; i < n; ++i) {
      below += xs[i] < x;
      equal += xs[i] == x;
    }
#endif
    std::uint32_t rank = below;
    if (equal > 1) {  // j itself is one
      ties = true;
      for (std::uint32_t i = 0; i < j; ++i) rank += xs[i] == x;
    }
    idx[rank] = j;
  }
  for (std::uint32_t a = 0; ties && a < n;) {
    std::uint32_t b = a + 1;
    while (b < n && xs[idx[b]] == xs[idx[a]]) ++b;
    if (b - a > 1)
      std::sort(idx.begin() + a, idx.begin() + b, [&](std::uint32_t u, std::uint32_t v) {
        return s.w[u].y() < s.w[v].y() || (s.w[u].y() == s.w[v].y() && u < v);
      });
    a = b;
  }
  s.state.assign(n, interior);
  std::vector<std::uint32_t>& chain = s.hull;
  // cross > t |ob|, squared (no root per test: the chain makes about 2n of them).
  auto turns_left = [&](std::uint32_t o, std::uint32_t a, std::uint32_t b) {
    const Eigen::Vector2d ob = s.w[b] - s.w[o];
    const double c = cross(s.w[a] - s.w[o], ob), t = s.tol[a] + std::max(s.tol[o], s.tol[b]);
    return c > 0.0 && c * c > t * t * ob.squaredNorm();
  };
  // Each chain sees only the points on its side of the line from the first to the last:
  // the others (on or beyond the line) cannot turn strictly left on it, and half the tests
  // go (the chains make most of the function's unpredictable branches). It is also more
  // right: a far image with a large tolerance (a near-copy of p) on the other side could
  // pop a robust vertex as "within tolerance" of a line to itself, then be popped in turn
  // (test AFarUncertainImageDoesNotHideAVertexOnTheOtherSide).
  const std::uint32_t first = idx.front(), last = idx.back();
  const Eigen::Vector2d span = s.w[last] - s.w[first];
  std::vector<std::uint32_t>& above = s.candidates;
  // Both sides listed first without a branch (which side a point falls is a coin toss).
  above.resize(n);
  std::vector<std::uint32_t>& below = s.below;
  below.resize(n);
  std::uint32_t above_count = 0, below_count = 0;
  for (std::uint32_t t = 1; t + 1 < n; ++t) {
    const std::uint32_t j = idx[t];
    const double side = cross(span, s.w[j] - s.w[first]);
    above[above_count] = j;
    above_count += side > 0.0;
    below[below_count] = j;
    below_count += side < 0.0;
  }
  above.resize(above_count);
  // The chain on a plain array and a count (no vector bookkeeping per push and pop): it
  // holds at most first, the points of both sides, last and first again.
  chain.resize(n + 1);
  std::uint32_t* const ch = chain.data();
  std::uint32_t size = 0;
  ch[size++] = first;
  for (std::uint32_t t = 0; t < below_count; ++t) {
    const std::uint32_t j = below[t];
    while (size >= 2 && !turns_left(ch[size - 2], ch[size - 1], j)) --size;
    ch[size++] = j;
  }
  if (n > 1) {
    while (size >= 2 && !turns_left(ch[size - 2], ch[size - 1], last)) --size;
    ch[size++] = last;
  }
  const std::uint32_t lower = size + 1;
  for (std::size_t t = above_count + 1; t-- > 0;) {
    const std::uint32_t j = t > 0 ? above[t - 1] : first;
    while (size >= lower && !turns_left(ch[size - 2], ch[size - 1], j)) --size;
    ch[size++] = j;
  }
  chain.resize(size);
  if (chain.size() > 1) chain.pop_back();  // the first point again
  const std::size_t h = chain.size();
  for (std::uint32_t j : chain) s.state[j] = vertex;

  // Other images on a hull edge are co-circular with p: members, unless that edge passes
  // through the origin (they then hide behind the edge's far vertex, on a ray from p).
  // A member lies within 2 max tol of an edge's line, so, the origin inside, at least
  // `inner` - 2 max tol from the origin, `inner` the distance to the nearest edge line: the
  // images nearer (those of the far neighbours, most of them) need no test.
  double inner = h >= 3 ? std::numeric_limits<double>::infinity() : 0.0, max_tol = 0.0;
  for (std::size_t e = 0; e < h && inner > 0.0; ++e) {
    const std::uint32_t a = chain[e], b = chain[(e + 1) % h];
    const Eigen::Vector2d ab = s.w[b] - s.w[a];
    const double len = ab.norm();
    inner = a == origin || b == origin || !(len > 0.0) ? 0.0 : std::min(inner, cross(ab, -s.w[a]) / len);
  }
  for (std::uint32_t j = 0; j < images; ++j) max_tol = std::max(max_tol, s.tol[j]);
  const double reach = inner - 4.0 * max_tol;
  std::vector<std::uint32_t>& near_hull = s.candidates;
  near_hull.clear();
  for (std::uint32_t j = 0; j < images; ++j)
    if (s.state[j] == interior && !(reach > 0.0 && s.w[j].squaredNorm() < reach * reach)) near_hull.push_back(j);
  for (std::size_t e = 0; e < h && h >= 2 && !near_hull.empty(); ++e) {
    const std::uint32_t a = chain[e], b = chain[(e + 1) % h];
    const Eigen::Vector2d ab = s.w[b] - s.w[a];
    const double len = ab.norm();
    if (len == 0.0) continue;
    const double edge_tol = std::max(s.tol[a], s.tol[b]);
    bool through_origin = a == origin || b == origin;
    if (!through_origin) {
      const Eigen::Vector2d ao = -s.w[a];
      const double along = ao.dot(ab);
      through_origin = std::abs(cross(ab, ao)) <= edge_tol * len && along >= 0.0 && along <= len * len;
    }
    if (through_origin) continue;
    for (std::uint32_t j : near_hull) {
      if (s.state[j] != interior) continue;
      if (std::abs(cross(ab, s.w[j] - s.w[a])) <= (s.tol[j] + edge_tol) * len) s.state[j] = member;
    }
  }
  for (std::uint32_t j = 0; j < images; ++j)
    if (s.state[j] != interior) ring.push_back(s.order[j]);
  std::sort(ring.begin(), ring.end());
}

std::vector<std::uint32_t> delaunay_ring_of_origin(std::span<const Eigen::Vector2d> q, double tolerance) {
  RingScratch scratch;
  std::vector<std::uint32_t> ring;
  delaunay_ring_of_origin(q, tolerance, ring, scratch);
  return ring;
}

void local_delaunay_ring(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> neighbours, double tolerance,
                         std::vector<std::uint32_t>& ring, RingScratch& s) {
  const LocalPlane plane = fit_local_plane(p, neighbours);
  const Eigen::Vector3d origin = p.cast<double>();
  s.q.resize(neighbours.size());
  for (std::size_t j = 0; j < neighbours.size(); ++j) {
    const Eigen::Vector3d d = neighbours[j].cast<double>() - origin;
    s.q[j] = Eigen::Vector2d(d.dot(plane.u), d.dot(plane.v));
  }
  delaunay_ring_of_origin(s.q, tolerance, ring, s);
}

std::vector<std::uint32_t> local_delaunay_ring(const Eigen::Vector3f& p, std::span<const Eigen::Vector3f> neighbours,
                                               double tolerance) {
  RingScratch scratch;
  std::vector<std::uint32_t> ring;
  local_delaunay_ring(p, neighbours, tolerance, ring, scratch);
  return ring;
}

double position_tolerance(std::span<const Eigen::Vector3f> points) {
  float m = 0.0f;
  for (const Eigen::Vector3f& x : points) m = std::max(m, x.cwiseAbs().maxCoeff());
  // Each of p and q is off by up to 2^-24 |x| per coordinate; their 2D difference by at
  // most 2 * sqrt(3) of that. Rounded up to 4.
  return 4.0 * std::ldexp(static_cast<double>(m), -24);
}

Adjacency delaunay_rings(std::span<const Eigen::Vector3f> points, const Adjacency& knn) {
  const std::size_t n = points.size();
  const double tolerance = position_tolerance(points);
  std::vector<std::vector<std::uint32_t>> rings(n);
#pragma omp parallel
  {
    RingScratch scratch;
    SheetScratch sheets;
    std::vector<Eigen::Vector3f> nb;
    std::vector<std::uint32_t> ids, ring;
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      const auto row = knn[i];
      nb.clear();
      ids.assign(row.begin(), row.end());
      for (std::uint32_t j : ids) nb.push_back(points[j]);
      const std::size_t kept = keep_own_sheet(points[i], nb, ids, sheets);  // as step 1
      local_delaunay_ring(points[i], std::span(nb.data(), kept), tolerance, ring, scratch);
      auto& out = rings[i];
      for (std::uint32_t j : ring) out.push_back(ids[j]);
      std::sort(out.begin(), out.end());
    }
  }
  Adjacency adj;
  adj.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) adj.offsets[i + 1] = adjacency_offset(std::uint64_t{adj.offsets[i]} + rings[i].size());
  adj.indices.reserve(adj.offsets[n]);
  for (auto& r : rings) adj.indices.insert(adj.indices.end(), r.begin(), r.end());
  return adj;
}

}  // namespace sharplines
