#include "sharplines/localise.hpp"

#include "pipeline/parallel_error.hpp"
#include "pipeline/points_within.hpp"
#include "pipeline/taubin.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace sharplines {

namespace {

// A face near a vertex: the height h(u, w) = a0 + a1 u + a2 w + a3 u^2 + a4 u w + a5 w^2
// over the frame (e1, e2, n) at c; a plane has a3 = a4 = a5 = 0. f(x) = n.(x-c) - h: zero
// on the surface, about the signed distance near it.
struct Face {
  Vec3 c = Vec3::Zero(), e1 = Vec3::Zero(), e2 = Vec3::Zero(), n = Vec3::Zero();
  std::array<double, 6> a{};
  bool quadric = false;
  double sigma = 0.0;  // robust spread of the points about the fit

  double value(const Vec3& x) const {
    const Vec3 d = x - c;
    const double u = d.dot(e1), w = d.dot(e2);
    return d.dot(n) - (a[0] + a[1] * u + a[2] * w + a[3] * u * u + a[4] * u * w + a[5] * w * w);
  }
  Vec3 gradient(const Vec3& x) const {
    const Vec3 d = x - c;
    const double u = d.dot(e1), w = d.dot(e2);
    return n - (a[1] + 2 * a[3] * u + a[4] * w) * e1 - (a[2] + a[4] * u + 2 * a[5] * w) * e2;
  }
  double distance(const Vec3& x) const { return std::abs(value(x)) / gradient(x).norm(); }
};

double median_of(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Principal-axes plane through `pts` (relative coordinates).
std::optional<Face> fit_plane(const std::vector<Vec3>& pts) {
  if (pts.size() < 3) return std::nullopt;
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : pts) centre += p;
  centre /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - centre) * (p - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ev = eig.eigenvalues();
  if (!(ev[1] > 0.0) || ev[0] > 0.5 * ev[1]) return std::nullopt;  // a line of points, or no plane
  Face f;
  f.c = centre;
  f.n = eig.eigenvectors().col(0);
  f.e1 = eig.eigenvectors().col(2);
  f.e2 = f.n.cross(f.e1);
  return f;
}

// Least squares of the height over the plane's frame: 3 terms (plane) or 6 (quadric).
// Returns the sum of squared residuals; false when singular.
bool fit_height(Face& f, const std::vector<Vec3>& pts, int terms, double& ss) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(pts.size()), terms);
  Eigen::VectorXd b(static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 d = pts[i] - f.c;
    const double u = d.dot(f.e1), w = d.dot(f.e2);
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    A(r, 0) = 1, A(r, 1) = u, A(r, 2) = w;
    if (terms == 6) A(r, 3) = u * u, A(r, 4) = u * w, A(r, 5) = w * w;
    b[r] = d.dot(f.n);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < terms) return false;
  const Eigen::VectorXd x = qr.solve(b);
  ss = (A * x - b).squaredNorm();
  f.a.fill(0.0);
  for (int k = 0; k < terms; ++k) f.a[static_cast<std::size_t>(k)] = x[k];
  f.quadric = terms == 6;
  return true;
}

// A robust fit of one face to `pts`: the plane, its points beyond 3 robust sigmas dropped
// (twice), then the quadric when the F-test prefers it. `kept` receives the points used.
std::optional<Face> fit_face(const std::vector<Vec3>& pts, const LocaliseParams& params, std::vector<Vec3>& kept) {
  const std::size_t min_points = static_cast<std::size_t>(params.min_points);
  kept = pts;
  std::optional<Face> f = fit_plane(kept);
  if (!f) return std::nullopt;
  std::vector<double> r;
  for (int pass = 0; pass < 2; ++pass) {
    r.clear();
    for (const Vec3& p : kept) r.push_back(std::abs(f->value(p)));
    std::vector<double> sorted = r;
    const double cut = 3.0 * 1.4826 * median_of(sorted);
    std::vector<Vec3> next;
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (r[i] <= cut) next.push_back(kept[i]);
    if (next.size() < min_points || next.size() == kept.size()) break;
    kept.swap(next);
    f = fit_plane(kept);
    if (!f) return std::nullopt;
  }
  if (kept.size() < min_points) return std::nullopt;
  double ss_plane = 0.0, ss_quadric = 0.0;
  Face plane = *f;
  if (!fit_height(plane, kept, 3, ss_plane)) return std::nullopt;
  Face best = plane;
  const double n = static_cast<double>(kept.size());
  if (kept.size() >= 12) {
    Face quad = *f;
    if (fit_height(quad, kept, 6, ss_quadric) && ss_quadric > 0.0) {
      const double F = ((ss_plane - ss_quadric) / 3.0) / (ss_quadric / (n - 6.0));
      if (F > params.curved_f) best = quad;
    } else if (ss_quadric == 0.0 && ss_plane > 0.0) {
      best = quad;  // exact quadric
    }
  }
  r.clear();
  for (const Vec3& p : kept) r.push_back(std::abs(best.value(p)));
  best.sigma = 1.4826 * median_of(r);
  return best;
}

// The point nearest `v` on all the faces (two: their intersection), by Gauss-Newton on
// their tangent planes; three or more: least squares. nullopt when it does not settle.
std::optional<Vec3> meet(const std::vector<const Face*>& faces, const Vec3& v, double min_sin, double tol) {
  const Eigen::Index k = static_cast<Eigen::Index>(faces.size());
  Vec3 x = v;
  for (int it = 0; it < 20; ++it) {
    Eigen::MatrixXd G(k, 3);
    Eigen::VectorXd f(k);
    for (Eigen::Index i = 0; i < k; ++i) {
      const Vec3 g = faces[static_cast<std::size_t>(i)]->gradient(x);
      const double len = g.norm();
      if (!(len > 0.0)) return std::nullopt;
      G.row(i) = g.transpose() / len;
      f[i] = faces[static_cast<std::size_t>(i)]->value(x) / len;
    }
    Vec3 y;
    if (k == 2) {
      if (Vec3(G.row(0).transpose()).cross(Vec3(G.row(1).transpose())).norm() < min_sin) return std::nullopt;
      // Closest point of {G (y - x) + f = 0} to v.
      const Eigen::Matrix2d gram = G * G.transpose();
      const Eigen::Vector2d lambda = gram.ldlt().solve(G * (v - x) + f);
      y = v - G.transpose() * lambda;
    } else {
      const Eigen::Matrix3d M = G.transpose() * G;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
      if (eig.eigenvalues()[0] < min_sin * min_sin) return std::nullopt;
      y = x + M.ldlt().solve(-G.transpose() * f);
    }
    if (!y.allFinite()) return std::nullopt;
    const double step = (y - x).norm();
    x = y;
    if (step < tol) return x;
  }
  return std::nullopt;
}

// The distance from x to the nearest of `pts`.
double nearest(const std::vector<Vec3>& pts, const Vec3& x) {
  double best = INFINITY;
  for (const Vec3& p : pts) best = std::min(best, (p - x).squaredNorm());
  return std::sqrt(best);
}

// The faces `used` of a vertex placed at x (relative coordinates): cluster, unit normal at x,
// and the direction along each face away from the line, towards its points' centre (across
// the crease's tangent when there are two faces).
VertexSides describe_sides(const std::vector<Face>& faces, const std::vector<std::vector<Vec3>>& side_points,
                           const std::vector<std::int32_t>& face_cluster, const std::vector<std::uint32_t>& face_sheet,
                           const std::array<std::size_t, 4>& used, std::size_t count, const Vec3& x, bool crease,
                           const std::vector<std::pair<std::uint32_t, float>>& found,
                           const std::vector<std::uint32_t>& sheet_of, const Clustering& clustering) {
  VertexSides out;
  out.count = static_cast<std::uint8_t>(count);
  for (std::size_t i = 0; i < count; ++i) {
    VertexSide& side = out.side[i];
    const std::size_t k = used[i];
    side.cluster = face_cluster[k];
    side.normal = faces[k].gradient(x).normalized();
    // The cluster's point nearest the vertex (ties: the lower index), on the face's sheet
    // where the cluster was split (the other sheet's would orient the face by the wrong side).
    const std::uint32_t sheet = face_sheet[k];
    float nearest = INFINITY;
    for (std::size_t h = 0; h < found.size(); ++h) {
      const auto& [p, d2] = found[h];
      if (clustering.label[p] == side.cluster && (!sheet || sheet_of[h] == sheet) && d2 < nearest)
        nearest = d2, side.point = p;
    }
  }
  const Vec3 tangent = crease && count == 2 ? Vec3(out.side[0].normal.cross(out.side[1].normal).normalized()) : Vec3::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    VertexSide& side = out.side[i];
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : side_points[used[i]]) centre += p;
    Vec3 d = centre / static_cast<double>(std::max<std::size_t>(side_points[used[i]].size(), 1)) - x;
    d -= d.dot(side.normal) * side.normal;
    d -= d.dot(tangent) * tangent;
    const double len = d.norm();
    side.inward = len > 0.0 && std::isfinite(len) ? Vec3(d / len) : Vec3::Zero();
  }
  return out;
}

// One candidate face: a large cluster's points within the ball, or one sheet of them, and its
// fit when split_into_sheets made it (fitted; `fit` when fit_ok, else the fit failed).
struct Piece {
  std::size_t points = 0;
  std::uint32_t sheet = 0;  // 0: all the cluster's points in the ball; else sheet_of's mark
  std::uint32_t cluster = 0;
  bool fitted = false, fit_ok = false;
  Face fit;

  void set_fit(const std::optional<Face>& f) {
    fitted = true;
    fit_ok = f.has_value();
    if (f) fit = *f;
  }
  std::optional<Face> cached_fit() const { return fit_ok ? std::optional<Face>(fit) : std::nullopt; }
};

Piece piece_of(std::size_t points, std::uint32_t sheet, std::uint32_t cluster) {
  Piece p;
  p.points = points, p.sheet = sheet, p.cluster = cluster;
  return p;
}

// A cluster whose fit spreads more than kSplitSpread times the widest of its sheets' fits is
// split (localise_lines): a thin wall's two sheets fitted together spread by about half its
// thickness, each alone by the noise. Only clusters spread more than kSplitFloor mean edges
// and more than kSplitSpread times the cloud's noise are looked at (a wall thinner than about
// 0.5 mean edges is a knife edge, and no sheet spreads less than the noise; looking at every
// cluster cost 0.07 s on the clean 1M cube, 40% of the localisation, and at noise 1.0 s the
// mean edge floor alone doubled it, 0.8-1.1 -> 1.4-1.8 s).
constexpr double kSplitSpread = 2.0;
constexpr double kSplitFloor = 0.25;
// The clusters looked at: the most populated (localise_lines fits 8 faces at most).
constexpr std::size_t kSplitClusters = 8;

struct SheetScratch {
  std::vector<std::uint32_t> sheet_of;  // per ball point (found's order): its sheet, 0 none
  std::vector<std::uint32_t> queue;
  std::vector<Vec3> pts, kept;
  std::vector<Piece> out;
};

// Splits each of the first kSplitClusters pieces of `pieces` (one per cluster, most populated
// first) into the sheets of its points in the ball, reachable from each other over step 1's
// adjacency by edges up to max_edge, when its fit spreads more than `floor` and more than
// kSplitSpread times the widest of its sheets' fits; sheets below min_points join
// the largest. found: the ball, sorted by index; pv: its centre. The pieces come out most
// populated first (stable), each looked at with its fit.
void split_into_sheets(const std::vector<std::pair<std::uint32_t, float>>& found, const Vec3& pv,
                       const WorkingPoints& points, const Clustering& clustering, const Adjacency& adjacency,
                       double spacing, double floor, const LocaliseParams& params, std::vector<Piece>& pieces,
                       SheetScratch& s) {
  const std::size_t min_points = static_cast<std::size_t>(std::max(params.min_points, 6));
  const double max_edge = detail::kSheetMaxEdge * spacing;
  const float max2 = static_cast<float>(max_edge * max_edge);
  const auto fit_of = [&](auto&& take) {  // the fit of the ball's points `take` accepts, as the caller fits
    s.pts.clear();
    for (std::size_t h = 0; h < found.size(); ++h)
      if (take(h)) s.pts.push_back(points.p[found[h].first].cast<double>() - pv);
    return fit_face(s.pts, params, s.kept);
  };
  s.sheet_of.assign(found.size(), 0);
  std::uint32_t next = 0;
  std::vector<Piece>& out = s.out;
  out.clear();
  for (std::size_t w = 0; w < pieces.size(); ++w) {
    Piece whole = pieces[w];
    if (w >= kSplitClusters) {
      out.push_back(whole);
      continue;
    }
    const auto c = static_cast<std::int32_t>(whole.cluster);
    whole.set_fit(fit_of([&](std::size_t h) { return clustering.label[found[h].first] == c; }));
    if (whole.fit_ok && whole.fit.sigma <= floor) {
      out.push_back(whole);
      continue;
    }
    const std::size_t first = out.size();
    std::uint32_t small = 0;  // the sheet that takes the pieces below min_points (0: none yet)
    std::size_t small_points = 0;
    for (std::size_t h0 = 0; h0 < found.size(); ++h0) {
      if (s.sheet_of[h0] || clustering.label[found[h0].first] != c) continue;
      const std::uint32_t mark = ++next;
      detail::flood_ball(found, points, adjacency, h0, max2, [&](std::uint32_t j) { return clustering.label[j] == c; },
                         s.sheet_of, mark, s.queue);
      if (s.queue.size() >= min_points) {
        out.push_back(piece_of(s.queue.size(), mark, whole.cluster));
      } else {
        if (!small) small = mark;
        for (std::uint32_t h : s.queue) s.sheet_of[h] = small;
        small_points += s.queue.size();
      }
    }
    // The small pieces join the largest sheet (or are one, all the cluster has here).
    std::size_t largest = first;
    for (std::size_t k = first; k < out.size(); ++k)
      if (out[k].points > out[largest].points) largest = k;
    if (small_points > 0) {
      if (largest == out.size()) {
        out.push_back(piece_of(small_points, small, whole.cluster));
      } else {
        out[largest].points += small_points;
        for (std::uint32_t& m : s.sheet_of)
          if (m == small) m = out[largest].sheet;
      }
    }
    bool split = out.size() - first >= 2;
    double widest = 0.0;
    for (std::size_t k = first; k < out.size() && split; ++k) {
      const std::uint32_t mark = out[k].sheet;
      out[k].set_fit(fit_of([&](std::size_t h) { return s.sheet_of[h] == mark; }));
      if (out[k].fit_ok) widest = std::max(widest, out[k].fit.sigma);
      else split = false;  // a sheet that cannot be fitted alone: the cluster stays whole
    }
    if (!split || (whole.fit_ok && whole.fit.sigma <= kSplitSpread * widest)) {
      out.resize(first);
      out.push_back(whole);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Piece& a, const Piece& b) { return a.points > b.points; });
  pieces.swap(out);
}

// Where a pair of faces around a vertex meets: its distance from the vertex, the pair, the place.
struct Meeting {
  double norm = 0.0;
  std::size_t a = 0, b = 0;
  Vec3 x = Vec3::Zero();
};

// The places a line vertex could take that choose_along_lines weighs (the nearest first), and
// the weight of the step between consecutive places against each vertex's move. Measured
// (corpus, 15 parts, mean F1 at T = 2 s at 0.3 / 1.0 s, uniform; against the nearest alone
// 0.7773 / 0.6477): weight 0.5 0.7767 / 0.6484, 1 0.7766 / 0.6498, 2 0.7772 / 0.6499, 4 0.7773 /
// 0.6488 (docs/LOCALISATION.md, "Along the line").
constexpr std::size_t kAlternatives = 4;
constexpr double kStepWeight = 2.0;

// One place per vertex along each run of placed vertices of degree 2 (every vertex of the run
// with at least one alternative, none a border vertex): the run's places that minimise the
// sum of each vertex's move plus kStepWeight x the distance between consecutive places
// (Viterbi over the run; ties: the nearer alternative). Two creases a few spacings apart (a narrow face, a thin
// wall's rim) both meet near a line between them; the nearest for each vertex alone zigzags
// between them. Writes `choice` (index into the alternatives); returns the vertices whose
// choice is not the nearest, in increasing order.
std::vector<std::uint32_t> choose_along_lines(const LineGraph& g,
                                              const std::vector<std::array<Vec3, kAlternatives>>& at,
                                              const std::vector<std::uint8_t>& count,
                                              std::vector<std::uint8_t>& choice) {
  const std::uint32_t nv = static_cast<std::uint32_t>(g.vertex_count());
  const auto in_run = [&](std::uint32_t v) {
    return g.degree(v) == 2 && count[v] > 0 && g.kind[v] != CurveKind::border;
  };
  std::vector<std::uint8_t> seen(nv, 0);
  std::vector<std::uint32_t> run, changed;
  std::vector<std::array<double, kAlternatives>> cost;
  std::vector<std::array<std::uint8_t, kAlternatives>> from;
  for (std::uint32_t start = 0; start < nv; ++start) {
    if (seen[start] || !in_run(start)) continue;
    // Back from start to the run's end (or round a loop to start), then forward from there.
    std::uint32_t end = start, previous = UINT32_MAX;
    for (;;) {
      const auto& nb = g.neighbours[end];
      const std::uint32_t next = nb[0] != previous ? nb[0] : nb[1];
      if (!in_run(next) || next == start) break;
      previous = end, end = next;
    }
    run.assign({end});
    seen[end] = 1;
    for (std::uint32_t here = end;;) {
      std::uint32_t next = UINT32_MAX;
      for (std::uint32_t w : g.neighbours[here])
        if (in_run(w) && !seen[w]) {
          next = w;
          break;
        }
      if (next == UINT32_MAX) break;
      seen[next] = 1;
      run.push_back(next);
      here = next;
    }
    if (run.size() < 2) continue;
    cost.assign(run.size(), {});
    from.assign(run.size(), {});
    for (std::size_t i = 0; i < run.size(); ++i) {
      const std::uint32_t v = run[i];
      for (std::size_t k = 0; k < count[v]; ++k) {
        const double move = (at[v][k] - g.position[v]).norm();
        if (i == 0) {
          cost[i][k] = move;
          continue;
        }
        const std::uint32_t u = run[i - 1];
        double best = INFINITY;
        for (std::size_t m = 0; m < count[u]; ++m) {
          const double c = cost[i - 1][m] + kStepWeight * (at[v][k] - at[u][m]).norm();
          if (c < best) best = c, from[i][k] = static_cast<std::uint8_t>(m);
        }
        cost[i][k] = best + move;
      }
    }
    std::size_t k = 0;
    const std::uint32_t last = run.back();
    for (std::size_t m = 1; m < count[last]; ++m)
      if (cost.back()[m] < cost.back()[k]) k = m;
    for (std::size_t i = run.size(); i-- > 0;) {
      choice[run[i]] = static_cast<std::uint8_t>(k);
      if (k != 0) changed.push_back(run[i]);
      if (i > 0) k = from[i][k];
    }
  }
  std::sort(changed.begin(), changed.end());
  return changed;
}

}  // namespace

LineGraph subdivide_long_edges(const LineGraph& lines, double max_length, std::size_t* added) {
  constexpr double kMaxPieces = 256.0;
  LineGraph g = lines;
  if (added) *added = 0;
  if (!(max_length > 0.0)) return g;
  for (const auto& [a, b] : lines.edges()) {
    const Vec3 pa = lines.position[a], pb = lines.position[b];
    const double length = (pb - pa).norm();
    if (!(length > max_length) || !std::isfinite(length)) continue;
    // At most kMaxPieces: a cloud of near duplicates has a mean edge near 0.
    const auto pieces = static_cast<std::uint32_t>(std::min(std::ceil(length / max_length), kMaxPieces));
    const CurveKind kind = lines.kind[a] == lines.kind[b] ? lines.kind[a] : CurveKind::sharp;
    g.remove_edge(a, b);
    std::uint32_t last = a;
    for (std::uint32_t k = 1; k < pieces; ++k) {
      const std::uint32_t nearer = 2 * k <= pieces ? a : b;
      const std::uint32_t v = g.add_vertex(pa + (static_cast<double>(k) / pieces) * (pb - pa), 0, false,
                                           lines.cluster[nearer], kind);
      g.add_edge(last, v);
      last = v;
    }
    g.add_edge(last, b);
  }
  if (added) *added = g.vertex_count() - lines.vertex_count();
  return g;
}

LineGraph localise_lines(const LineGraph& lines, const ClusterGraph& all, const WorkingPoints& points,
                         const Clustering& clustering, double spacing, const LocaliseParams& params,
                         bool noisy, LocaliseStats* stats, std::vector<VertexSides>* sides,
                         std::vector<FacesMeet>* meets, const Adjacency* adjacency, double noise) {
  if (clustering.label.size() != points.size() || all.vertex_count() != clustering.count())
    throw std::invalid_argument("localise_lines: G_all, points and clustering do not match");
  LocaliseStats local;
  LocaliseStats& st = stats ? *stats : local;
  st = LocaliseStats{};
  LineGraph g = lines;
  const std::size_t nv = g.vertex_count();
  if (sides) sides->assign(nv, VertexSides{});
  std::vector<FacesMeet> local_meets;
  std::vector<FacesMeet>& meet_at = meets ? *meets : local_meets;
  meet_at.assign(nv, FacesMeet::too_few_faces);
  if (!(spacing > 0.0) || points.size() == 0 || nv == 0) {
    st.unfitted = nv;
    return g;
  }
  const double radius = (noisy ? params.noisy_radius : params.radius) * spacing, max_move = params.max_move * spacing;
  const double exclude = params.exclude * spacing;
  const double max_gap = (noisy ? params.noisy_max_gap : params.max_gap) * spacing;
  const double max_off = noisy ? params.noisy_max_off : params.max_off;  // in local mean edges
  const double min_sin = std::sin(params.min_angle_deg * std::numbers::pi / 180.0);
  const std::size_t min_points = static_cast<std::size_t>(std::max(params.min_points, 6));

  // Points within the radius (points_within.hpp). Members are sorted by index before use.
  const detail::PointsWithin near(points, radius);
  const bool use_sheets = adjacency && adjacency->size() == points.size();
  const double split_floor = std::max(kSplitFloor * spacing, kSplitSpread * std::max(noise, 0.0));

  enum Outcome : std::uint8_t { kept = 0, moved = 1, moved_junction = 2 };
  // Per vertex: the places it could take (choose_along_lines), the one chosen; the vertices
  // placed again on another than the nearest.
  std::vector<std::array<Vec3, kAlternatives>> alternative_at(nv);
  std::vector<std::uint8_t> alternative_count(nv, 0), choice(nv, 0);
  std::vector<std::uint32_t> rechosen;
  std::vector<Vec3> target(nv);
  std::vector<std::uint8_t> outcome(nv, kept);
  std::vector<std::uint8_t> quadrics(nv, 0);
  detail::ParallelError error;

#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<std::uint32_t> labels;
    std::vector<std::vector<Vec3>> side_points;
    std::vector<Vec3> kept_points;
    std::vector<Face> faces;
    std::vector<std::int32_t> face_cluster;  // per face: its most populated cluster
    std::vector<std::uint32_t> face_sheet;   // ... and that cluster's sheet (Piece::sheet)
    std::vector<float> distances2;
    std::vector<Piece> pieces;
    SheetScratch sheets;
    std::vector<Meeting> meetings;
    std::vector<std::pair<std::size_t, double>> alternatives;  // (meeting, off the data)
    // Places v; `chosen` (pass 3) the alternative to take, else the nearest meeting.
    const auto place = [&](std::uint32_t v, bool chosen) {
        const Vec3 pv = g.position[v];
        const Eigen::Vector3f q = pv.cast<float>();
        near.find(q, found);
        std::sort(found.begin(), found.end());
        // The large clusters in the ball, by points (most first; ties by id).
        labels.clear();
        for (const auto& hit : found) {
          const std::int32_t c = clustering.label[hit.first];
          if (c >= 0 && all.large[static_cast<std::size_t>(c)]) labels.push_back(static_cast<std::uint32_t>(c));
        }
        std::sort(labels.begin(), labels.end());
        std::vector<std::pair<std::size_t, std::uint32_t>> counts;  // (count, cluster)
        for (std::size_t i = 0; i < labels.size();) {
          std::size_t j = i;
          while (j < labels.size() && labels[j] == labels[i]) ++j;
          if (j - i >= min_points) counts.emplace_back(j - i, labels[i]);
          i = j;
        }
        std::stable_sort(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        // A cluster's points in the ball by sheet: one cluster can hold both sides of a thin
        // wall (grown round its end), and one fit through both sheets is their mid-plane, a
        // face no crease lies on, which every other face then joins (shape at 1.0 s: 78% of
        // the vertices 2-6 s off its creases saw one face). Each piece reachable over step 1's
        // edges within the ball (kSheetMaxEdge mean edges) is a candidate face, the pieces
        // below min_points joining the largest; split only where the cluster's own fit spreads
        // more than kSplitSpread times its pieces' (two pieces of one curved face fit as well
        // together as apart: splitting them made faces that met along no crease).
        pieces.clear();
        for (const auto& [count, c] : counts) pieces.push_back(piece_of(count, 0, static_cast<std::uint32_t>(c)));
        if (use_sheets)
          split_into_sheets(found, pv, points, clustering, *adjacency, spacing, split_floor, params, pieces, sheets);
        const bool border = g.kind[v] == CurveKind::border;
        const bool junction = !border && g.degree(v) >= 3;
        // Faces: the large clusters in the ball, most populated first, a cluster joining
        // the first face whose surface its points lie on (noisy clouds split a curved face
        // into many large clusters, and two pieces of one face do not make a crease).
        side_points.clear();
        faces.clear();
        face_cluster.clear();
        face_sheet.clear();
        std::vector<Vec3> pts;
        for (std::size_t k = 0; k < pieces.size() && k < 8; ++k) {
          pts.clear();
          const Piece& piece = pieces[k];
          for (std::size_t h = 0; h < found.size(); ++h)
            if (piece.sheet ? sheets.sheet_of[h] == piece.sheet
                            : clustering.label[found[h].first] == static_cast<std::int32_t>(piece.cluster))
              pts.push_back(points.p[found[h].first].cast<double>() - pv);  // relative to v: precision
          const std::optional<Face> f = piece.fitted ? piece.cached_fit() : fit_face(pts, params, kept_points);
          if (!f) continue;
          bool joined = false;
          for (std::size_t j = 0; j < faces.size() && !joined; ++j) {
            std::vector<double> d;
            for (const Vec3& p : pts) d.push_back(faces[j].distance(p));
            if (median_of(d) > 3.0 * std::max(faces[j].sigma, f->sigma) + 0.05 * spacing) continue;
            side_points[j].insert(side_points[j].end(), pts.begin(), pts.end());
            if (const std::optional<Face> merged = fit_face(side_points[j], params, kept_points)) faces[j] = *merged;
            joined = true;
          }
          if (!joined) {
            side_points.push_back(pts), faces.push_back(*f);
            face_cluster.push_back(static_cast<std::int32_t>(piece.cluster));
            face_sheet.push_back(piece.sheet);
          }
        }
        {
          std::vector<std::size_t> by_size(faces.size());
          for (std::size_t k = 0; k < by_size.size(); ++k) by_size[k] = k;
          std::stable_sort(by_size.begin(), by_size.end(), [&](std::size_t x, std::size_t y) {
            return side_points[x].size() > side_points[y].size();
          });
          // A border vertex lies on one face: the one whose surface passes nearest to it, not
          // the most populated one in the ball (at an occlusion shadow that is often the wall
          // beside the seen floor, and the projection onto it left the data).
          if (border)
            std::stable_sort(by_size.begin(), by_size.end(), [&](std::size_t x, std::size_t y) {
              return faces[x].distance(Vec3::Zero()) < faces[y].distance(Vec3::Zero());
            });
          // A vertex of degree 1 or 2 keeps every face: its pair is sought among all (below).
          const std::size_t want = border ? 1 : junction ? std::min<std::size_t>(g.degree(v), 4) : faces.size();
          if (by_size.size() > want) by_size.resize(want);
          std::vector<std::vector<Vec3>> sp;
          std::vector<Face> fs;
          std::vector<std::int32_t> fc;
          std::vector<std::uint32_t> fh;
          for (std::size_t k : by_size) {
            sp.push_back(std::move(side_points[k])), fs.push_back(faces[k]), fc.push_back(face_cluster[k]);
            fh.push_back(face_sheet[k]);
          }
          side_points.swap(sp);
          faces.swap(fs);
          face_cluster.swap(fc);
          face_sheet.swap(fh);
        }
        if (faces.size() < (border ? 1u : junction ? 3u : 2u)) {
          if (faces.size() == 1 && !border) meet_at[v] = FacesMeet::one_face;
          return;
        }
        meet_at[v] = FacesMeet::no_meeting;
        std::vector<std::uint8_t> ok(faces.size(), 1);
        // The faces the crease exclusion refits: the three most populated for a vertex of
        // degree 1 or 2 (over all of them, the refits cost sh2 at 0.3 s 0.03 of F1).
        const std::size_t nf = border || junction ? faces.size() : std::min<std::size_t>(faces.size(), 3);
        // The crease's own points left out: those whose projection onto their face lies
        // within `exclude` of its intersection with another face. Measured along the face,
        // not off it: a cut by the distance to the other face would keep the points the
        // noise pushed away from it and drop the others, and bias the fit.
        if (nf > 1 && exclude > 0.0) {
          std::vector<Face> refit = faces;
          std::vector<std::pair<Vec3, Vec3>> crease;  // point and direction, per pair (k, j)
          crease.assign(nf * nf, {Vec3::Zero(), Vec3::Zero()});
          for (std::size_t k = 0; k < nf; ++k)
            for (std::size_t j = k + 1; j < nf; ++j) {
              if (!ok[k] || !ok[j]) continue;
              const std::optional<Vec3> x = meet({&faces[k], &faces[j]}, Vec3::Zero(), min_sin, 1e-6 * spacing);
              if (!x || x->norm() > radius) continue;
              const Vec3 t = faces[k].gradient(*x).cross(faces[j].gradient(*x)).normalized();
              crease[k * nf + j] = crease[j * nf + k] = {*x, t};
            }
          for (std::size_t k = 0; k < nf; ++k) {
            if (!ok[k]) continue;
            std::vector<Vec3> away;
            for (const Vec3& p : side_points[k]) {
              bool near = false;
              for (std::size_t j = 0; j < nf && !near; ++j) {
                const auto& [x, t] = crease[k * nf + j];
                if (j == k || t.isZero()) continue;
                const Vec3 nk = faces[k].gradient(x).normalized();
                Vec3 d = p - x;
                d -= d.dot(nk) * nk;
                d -= d.dot(t) * t;
                near = d.norm() < exclude;
              }
              if (!near) away.push_back(p);
            }
            const std::optional<Face> f = fit_face(away, params, kept_points);
            if (f) refit[k] = *f;  // else: the first fit
          }
          faces.swap(refit);
        }
        const Vec3 origin = Vec3::Zero();  // v, in the relative coordinates
        std::optional<Vec3> best;
        std::uint8_t quads = 0;
        std::array<std::size_t, 4> used{};  // the faces the vertex is placed on
        std::size_t used_count = 0;
        if (border) {
          if (!ok[0]) return;
          used_count = 1;
          Vec3 x = origin;  // Newton projection onto the surface
          for (int it = 0; it < 10; ++it) {
            const Vec3 gr = faces[0].gradient(x);
            x -= faces[0].value(x) * gr / gr.squaredNorm();
          }
          if (x.allFinite()) best = x;
          quads = faces[0].quadric;
        } else if (junction) {
          std::vector<const Face*> use;
          for (std::size_t k = 0; k < faces.size(); ++k)
            if (ok[k]) use.push_back(&faces[k]), quads += faces[k].quadric, used[used_count++] = k;
          if (use.size() >= 3) best = meet(use, origin, min_sin, 1e-6 * spacing);
          for (std::size_t k = 0; k < faces.size() && best; ++k)
            if (ok[k] && nearest(side_points[k], *best) > max_gap) best.reset();
        }
        // How far x lies from every point, in local mean edges: in the spacing where the vertex
        // was (density varies: scanners), from its 8th nearest point: for points spread evenly
        // over a surface, about sqrt(8 / pi) over the root of the density, and the mean edge
        // about 1.1 over it.
        const auto local_edges_off_the_data = [&](const Vec3& x) {
          distances2.clear();
          for (const auto& hit : found) distances2.push_back(hit.second);
          const double edge = detail::local_mean_edge(distances2, 0, spacing);
          double off2 = INFINITY;
          for (const auto& hit : found)
            off2 = std::min(off2, (points.p[hit.first].cast<double>() - pv - x).squaredNorm());
          return std::sqrt(off2) / edge;
        };
        // The pair of faces whose intersection is nearest, of all those fitted: of the three
        // most populated only, the second face of a crease beside larger ones (a strip, a bulb
        // beside a cylinder split into facets) was often missing (docs/REAL_PARTS.md, "Faces
        // that meet": corpus mean F1 +0.001 to +0.010; the three first, the rest only where
        // those do not meet: 0.003 less on 20 clouds).
        meetings.clear();
        if (!border && !junction) {
          for (std::size_t a = 0; a < faces.size(); ++a)
            for (std::size_t b = a + 1; b < faces.size(); ++b) {
              if (!ok[a] || !ok[b]) continue;
              const std::optional<Vec3> x = meet({&faces[a], &faces[b]}, origin, min_sin, 1e-6 * spacing);
              if (!x || nearest(side_points[a], *x) > max_gap || nearest(side_points[b], *x) > max_gap) continue;
              meetings.push_back({x->norm(), a, b, *x});
            }
          // Nearest first; of equally near ones the first pair (the order they were sought in).
          std::stable_sort(meetings.begin(), meetings.end(),
                           [](const Meeting& x, const Meeting& y) { return x.norm < y.norm; });
          if (!meetings.empty()) {
            const Meeting& m = meetings.front();
            best = m.x;
            quads = static_cast<std::uint8_t>(faces[m.a].quadric + faces[m.b].quadric);
            used = {m.a, m.b, 0, 0};
            used_count = 2;
          }
        }
        // No pair met within max_gap of their points: a fillet wider than that, or a narrow
        // face or a blade's curved edge (counting the first when the meeting point is off the
        // part cost the propeller at 0.1 s 0.04 of F1: its blades' faces meet off it too).
        if (!best) return;
        meet_at[v] = FacesMeet::too_far;
        if (best->norm() > max_move) return;
        meet_at[v] = FacesMeet::off_the_data;
        double off = border ? 0.0 : local_edges_off_the_data(*best);
        if (off > max_off) return;  // on the data, not at the corner of two faces off the part
        // The places a vertex of degree 1 or 2 could take (the nearest first): where each
        // pair meets within max_move and max_off; choose_along_lines picks one per vertex
        // so that the line does not zigzag between two creases beside it.
        if (!border && !junction) {
          alternatives.assign({{0, off}});
          for (std::size_t k = 1; k < meetings.size() && alternatives.size() < kAlternatives; ++k) {
            if (meetings[k].norm > max_move) break;
            const double o = local_edges_off_the_data(meetings[k].x);
            if (o <= max_off) alternatives.emplace_back(k, o);
          }
          if (!chosen) {
            alternative_count[v] = static_cast<std::uint8_t>(alternatives.size());
            for (std::size_t k = 0; k < alternatives.size(); ++k)
              alternative_at[v][k] = pv + meetings[alternatives[k].first].x;
          } else if (choice[v] < alternatives.size()) {
            const auto& [k, o] = alternatives[choice[v]];
            const Meeting& m = meetings[k];
            best = m.x, off = o;
            quads = static_cast<std::uint8_t>(faces[m.a].quadric + faces[m.b].quadric);
            used = {m.a, m.b, 0, 0};
          }
        }
        if (sides) {
          VertexSides& vs = (*sides)[v];
          vs = describe_sides(faces, side_points, face_cluster, face_sheet, used, used_count, *best,
                              !border && !junction, found, sheets.sheet_of, clustering);
          for (std::size_t i = 0; i < vs.count; ++i)  // from the vertex as moved (curve_geometry.cpp: max_reach)
            if (vs.side[i].point < points.size())
              vs.side[i].reach = (points.p[vs.side[i].point].cast<double>() - (pv + *best)).norm() / spacing;
        }
        meet_at[v] = noisy && off > params.noisy_met_off ? FacesMeet::placed_loosely : FacesMeet::placed;
        target[v] = pv + *best;
        outcome[v] = junction ? moved_junction : moved;
        quadrics[v] = quads;
    };
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t vi = 0; vi < static_cast<std::int64_t>(nv); ++vi)
      error.run([&] { place(static_cast<std::uint32_t>(vi), false); });
#pragma omp single
    error.run([&] { rechosen = choose_along_lines(g, alternative_at, alternative_count, choice); });
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(rechosen.size()); ++k)
      error.run([&] { place(rechosen[static_cast<std::size_t>(k)], true); });
  }
  error.rethrow();

  std::vector<std::uint8_t> fixed(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (outcome[v] == kept) {
      ++st.unfitted;
      continue;
    }
    g.position[v] = target[v];
    fixed[v] = 1;
    ++st.moved;
    st.junctions += outcome[v] == moved_junction;
    st.quadrics += quadrics[v];
  }
  const SmoothParams taubin_steps;  // the Taubin steps of smooth_taubin's defaults
  detail::taubin(g, fixed, taubin_steps.lambda, taubin_steps.mu, params.smooth_iterations);
  return g;
}

}  // namespace sharplines
