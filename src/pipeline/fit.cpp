// Lines, arcs, circles and cubic B-splines fitted to the curve network (fit.hpp).
#include "sharplines/fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace sharplines {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

using Chain = std::vector<Vec3>;  // a piece's vertices; a closed loop repeats its first at the end

struct Deviation {
  double max = 0.0, sum_sq = 0.0;
  std::size_t count = 0;
  void add(double d) {
    max = std::max(max, d);
    sum_sq += d * d;
    ++count;
  }
};

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// ---- lines ----------------------------------------------------------------------------

std::optional<Deviation> fit_line(const Chain& p, std::size_t i, std::size_t j, double tol) {
  Deviation dev;
  if ((p[j] - p[i]).squaredNorm() == 0.0) return std::nullopt;  // a loop is no line
  for (std::size_t k = i + 1; k < j; ++k) {
    const double d = segment_distance(p[i], p[j], p[k]);
    if (d > tol) return std::nullopt;
    dev.add(d);
  }
  return dev;
}

// ---- arcs and circles -----------------------------------------------------------------

struct Circle {
  Vec3 centre, normal, e1;  // e1: unit vector from the centre towards the start
  double radius = 0.0, sweep = two_pi;
};

// Angle of q - centre counter-clockwise from e1 around normal, in [0, 2 pi).
double angle_of(const Circle& c, const Vec3& q) {
  const Vec3 v = q - c.centre;
  const double a = std::atan2(v.dot(c.normal.cross(c.e1)), v.dot(c.e1));
  return a < 0 ? a + two_pi : a;
}

double circle_distance(const Circle& c, const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 v = q - c.centre;
  const double h = v.dot(c.normal);
  const double rho = (v - h * c.normal).norm();
  if (c.sweep < two_pi && angle_of(c, q) > c.sweep) return std::min((q - a).norm(), (q - b).norm());
  return std::hypot(rho - c.radius, h);
}

Vec3 plane_normal(const Chain& p, std::size_t i, std::size_t j) {
  Vec3 mean = Vec3::Zero();
  for (std::size_t k = i; k <= j; ++k) mean += p[k];
  mean /= static_cast<double>(j - i + 1);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = i; k <= j; ++k) cov += (p[k] - mean) * (p[k] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return eig.eigenvectors().col(0);
}

// Between its vertices too, the arc must follow the polyline: the vertices' angles must
// advance along it, and its point halfway between two consecutive ones must lie within tol
// (plus the sagitta over that step) of the segment joining them.
bool between_vertices_ok(const Circle& c, const Chain& p, std::size_t i, std::size_t j, double tol) {
  double previous = 0.0;
  for (std::size_t k = i; k < j; ++k) {
    double next = k + 1 == j ? c.sweep : angle_of(c, p[k + 1]);
    if (next > 0.5 * (c.sweep + two_pi)) next -= two_pi;  // just before the start
    next = std::clamp(next, 0.0, c.sweep);
    if (next < previous - tol / c.radius) return false;  // the polyline runs back
    const double mid = 0.5 * (previous + next);
    const Vec3 e2 = c.normal.cross(c.e1);
    const Vec3 q = c.centre + c.radius * (std::cos(mid) * c.e1 + std::sin(mid) * e2);
    // A sampled arc's chord is its sagitta away from it: allowed on top of tol.
    const double sagitta = c.radius * (1.0 - std::cos(0.5 * (next - previous)));
    if (segment_distance(p[k], p[k + 1], q) > tol + sagitta) return false;
    previous = next;
  }
  return true;
}

// The arc through p[i] and p[j] (exactly) closest to the vertices between, in the plane
// through both nearest the vertices' best-fit plane.
std::optional<std::pair<Circle, Deviation>> fit_arc(const Chain& p, std::size_t i, std::size_t j, double tol) {
  if (j < i + 2) return std::nullopt;
  const Vec3 a = p[i], b = p[j];
  const double chord = (b - a).norm();
  if (chord == 0.0) return std::nullopt;
  const Vec3 dh = (b - a) / chord;
  Vec3 n = plane_normal(p, i, j);
  n -= n.dot(dh) * dh;
  if (n.norm() < 1e-9) return std::nullopt;
  n.normalize();
  const Vec3 u = n.cross(dh), m = 0.5 * (a + b);
  const double h = 0.5 * chord;
  // Algebraic fit of the centre m + t u (linear in t), then Gauss-Newton on the distances.
  double num = 0.0, den = 0.0;
  for (std::size_t k = i + 1; k < j; ++k) {
    const Vec3 q = p[k] - m;
    const double z = q.dot(n);
    const double w = 2.0 * u.dot(q), d = q.squaredNorm() - z * z - h * h;
    num += w * d;
    den += w * w;
  }
  if (den <= 0.0) return std::nullopt;
  double t = num / den;
  for (int it = 0; it < 5; ++it) {
    double g = 0.0, hh = 0.0;
    const double r = std::sqrt(h * h + t * t);
    const Vec3 c = m + t * u;
    for (std::size_t k = i + 1; k < j; ++k) {
      Vec3 q = p[k] - c;
      q -= q.dot(n) * n;
      const double rho = q.norm();
      if (rho == 0.0) continue;
      const double e = rho - r, de = -q.dot(u) / rho - t / r;
      g += e * de;
      hh += de * de;
    }
    if (hh <= 0.0) break;
    t -= g / hh;
  }
  Circle c;
  c.centre = m + t * u;
  c.radius = std::sqrt(h * h + t * t);
  if (!std::isfinite(c.radius) || c.radius > 1e4 * chord) return std::nullopt;  // straight: a line's job
  c.normal = n;
  c.e1 = (a - c.centre) / c.radius;
  double end = angle_of(c, b);
  if (angle_of(c, p[(i + j) / 2]) > end) {  // the vertices run clockwise: turn the normal over
    c.normal = -n;
    end = angle_of(c, b);
  }
  if (!(end > 1e-9 && end < two_pi - 1e-9)) return std::nullopt;
  c.sweep = end;
  // An arc much longer than the polyline goes the long way round (a polyline that turns back
  // at its start, as near a moved junction, invites one through its first vertices).
  double path = 0.0;
  for (std::size_t k = i; k < j; ++k) path += (p[k + 1] - p[k]).norm();
  if (c.radius * c.sweep > 1.5 * path + 2.0 * tol) return std::nullopt;
  Deviation dev;
  for (std::size_t k = i + 1; k < j; ++k) {
    const double d = circle_distance(c, p[k], a, b);
    if (d > tol) return std::nullopt;
    dev.add(d);
  }
  if (!between_vertices_ok(c, p, i, j, tol)) return std::nullopt;
  return std::make_pair(c, dev);
}

// One circle through a closed loop p[0 .. n) (p[n] == p[0]), or nothing.
std::optional<std::pair<Circle, Deviation>> fit_circle(const Chain& p, double tol) {
  const std::size_t n = p.size() - 1;
  if (n < 6) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) mean += p[k];
  mean /= static_cast<double>(n);
  const Vec3 normal = plane_normal(p, 0, n - 1);
  const Vec3 ex = normal.unitOrthogonal(), ey = normal.cross(ex);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(n), 3);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double x = (p[k] - mean).dot(ex), y = (p[k] - mean).dot(ey);
    const auto r = static_cast<Eigen::Index>(k);
    m(r, 0) = x, m(r, 1) = y, m(r, 2) = 1.0;
    rhs(r) = -(x * x + y * y);
  }
  const Eigen::Vector3d abc = m.colPivHouseholderQr().solve(rhs);
  double cx = -0.5 * abc(0), cy = -0.5 * abc(1);
  const double r2 = cx * cx + cy * cy - abc(2);
  if (!(r2 > 0)) return std::nullopt;
  double r = std::sqrt(r2);
  for (int it = 0; it < 5; ++it) {  // Gauss-Newton on the geometric distances
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jte = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      const double x = (p[k] - mean).dot(ex) - cx, y = (p[k] - mean).dot(ey) - cy;
      const double rho = std::hypot(x, y);
      if (rho == 0.0) continue;
      const Eigen::Vector3d jac(-x / rho, -y / rho, -1.0);
      jtj += jac * jac.transpose();
      jte += jac * (rho - r);
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(jte);
    if (!step.allFinite()) break;
    cx -= step(0), cy -= step(1), r -= step(2);
  }
  Circle c;
  c.centre = mean + cx * ex + cy * ey;
  c.radius = r;
  c.normal = normal;
  // Turn the normal so that the loop runs counter-clockwise around it.
  double turn = 0.0;
  for (std::size_t k = 0; k < n; ++k) turn += (p[k] - c.centre).cross(p[k + 1] - c.centre).dot(normal);
  if (turn < 0) c.normal = -normal;
  Vec3 v = p[0] - c.centre;
  v -= v.dot(c.normal) * c.normal;
  if (!(r > 0) || v.norm() == 0.0) return std::nullopt;
  c.e1 = v.normalized();
  Deviation dev;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = circle_distance(c, p[k], p[0], p[0]);
    if (d > tol) return std::nullopt;
    dev.add(d);
  }
  if (!between_vertices_ok(c, p, 0, n, tol)) return std::nullopt;
  return std::make_pair(c, dev);
}

// ---- cubic B-splines --------------------------------------------------------------------

constexpr int degree = 3;

int find_span(const std::vector<double>& knots, int controls, double u) {
  if (u >= knots[static_cast<std::size_t>(controls)]) return controls - 1;
  int lo = degree, hi = controls;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (u < knots[static_cast<std::size_t>(mid)]) hi = mid;
    else lo = mid;
  }
  return lo;
}

// The degree + 1 non-zero basis functions at u (The NURBS Book, A2.2).
void basis(const std::vector<double>& U, int span, double u, double out[degree + 1]) {
  double left[degree + 1], right[degree + 1];
  out[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = u - U[static_cast<std::size_t>(span + 1 - j)];
    right[j] = U[static_cast<std::size_t>(span + j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double den = right[r + 1] + left[j - r];
      const double tmp = den != 0.0 ? out[r] / den : 0.0;
      out[r] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    out[j] = saved;
  }
}

Vec3 spline_point(const std::vector<Vec3>& controls, const std::vector<double>& knots, double u) {
  const int m = static_cast<int>(controls.size());
  const int span = find_span(knots, m, u);
  double nb[degree + 1];
  basis(knots, span, u, nb);
  Vec3 out = Vec3::Zero();
  for (int r = 0; r <= degree; ++r) out += nb[r] * controls[static_cast<std::size_t>(span - degree + r)];
  return out;
}

std::vector<double> uniform_knots(int controls) {
  std::vector<double> k;
  const int inner = controls - degree;  // number of knot spans
  for (int i = 0; i <= degree; ++i) k.push_back(0.0);
  for (int i = 1; i < inner; ++i) k.push_back(static_cast<double>(i) / inner);
  for (int i = 0; i <= degree; ++i) k.push_back(1.0);
  return k;
}

struct Spline {
  std::vector<Vec3> controls;
  std::vector<double> knots;
  Deviation dev;
};

// Least-squares cubic spline with `m` controls and uniform knots through q[i] and q[j]
// exactly; parameters by chord length, then moved to the closest curve points twice.
std::optional<Spline> fit_spline(const Chain& q, std::size_t i, std::size_t j, int m, double tol) {
  const std::size_t n = j - i + 1;
  if (m < degree + 1 || n < static_cast<std::size_t>(m)) return std::nullopt;
  std::vector<double> u(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) u[k] = u[k - 1] + (q[i + k] - q[i + k - 1]).norm();
  if (u.back() == 0.0) return std::nullopt;
  for (double& x : u) x /= u.back();
  u.back() = 1.0;
  Spline s;
  s.knots = uniform_knots(m);
  s.controls.assign(static_cast<std::size_t>(m), Vec3::Zero());
  s.controls.front() = q[i];
  s.controls.back() = q[j];
  const int free = m - 2;
  for (int round = 0; round < 3; ++round) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(free, free);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free, 3);
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const int span = find_span(s.knots, m, u[k]);
      double nb[degree + 1];
      basis(s.knots, span, u[k], nb);
      Vec3 r = q[i + k];
      for (int t = 0; t <= degree; ++t) {
        const int c = span - degree + t;
        if (c == 0) r -= nb[t] * q[i];
        if (c == m - 1) r -= nb[t] * q[j];
      }
      for (int t = 0; t <= degree; ++t) {
        const int c = span - degree + t - 1;
        if (c < 0 || c >= free) continue;
        rhs.row(c) += nb[t] * r.transpose();
        for (int v = 0; v <= degree; ++v) {
          const int d = span - degree + v - 1;
          if (d >= 0 && d < free) a(c, d) += nb[t] * nb[v];
        }
      }
    }
    // A faint pull of each control towards its neighbours keeps spans without vertices solvable.
    const double lambda = 1e-6 * static_cast<double>(n) / m;
    for (int c = 0; c < free; ++c) {
      a(c, c) += 2 * lambda;
      if (c > 0) a(c, c - 1) -= lambda;
      else rhs.row(c) += lambda * q[i].transpose();
      if (c + 1 < free) a(c, c + 1) -= lambda;
      else rhs.row(c) += lambda * q[j].transpose();
    }
    const Eigen::MatrixXd x = a.ldlt().solve(rhs);
    if (!x.allFinite()) return std::nullopt;
    for (int c = 0; c < free; ++c) s.controls[static_cast<std::size_t>(c + 1)] = x.row(c).transpose();
    // Parameter correction: Gauss-Newton steps towards the closest point.
    for (std::size_t k = 1; k + 1 < n; ++k) {
      for (int it = 0; it < 2; ++it) {
        const double e = 1e-6;
        const double lo = std::max(0.0, u[k] - e), hi = std::min(1.0, u[k] + e);
        const Vec3 d = (spline_point(s.controls, s.knots, hi) - spline_point(s.controls, s.knots, lo)) / (hi - lo);
        const double dd = d.squaredNorm();
        if (dd == 0.0) break;
        u[k] = std::clamp(u[k] - (spline_point(s.controls, s.knots, u[k]) - q[i + k]).dot(d) / dd, 0.0, 1.0);
      }
    }
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double d = (spline_point(s.controls, s.knots, u[k]) - q[i + k]).norm();
    if (d > tol) return std::nullopt;
    s.dev.add(d);
  }
  // Between the vertices too: no overshoot beyond tol of the segment joining two of them,
  // plus an eighth of its length (the sagitta of a 60 degree arc over it), as sparse
  // vertices on a curve need (the lever's polylines let a spline bulge by 240 s without it).
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (u[k + 1] < u[k]) return std::nullopt;
    const Vec3 mid = spline_point(s.controls, s.knots, 0.5 * (u[k] + u[k + 1]));
    const double chord = (q[i + k + 1] - q[i + k]).norm();
    if (segment_distance(q[i + k], q[i + k + 1], mid) > tol + 0.125 * chord) return std::nullopt;
  }
  return s;
}

// The spline with the fewest controls (from 4 up to max_controls) within tol, or nothing.
std::optional<Spline> fewest_spline(const Chain& q, std::size_t i, std::size_t j, int max_controls, double tol) {
  max_controls = std::min<int>(max_controls, static_cast<int>(j - i + 1));
  if (max_controls < degree + 1) return std::nullopt;
  std::optional<Spline> best = fit_spline(q, i, j, max_controls, tol);
  if (!best) return std::nullopt;
  int lo = degree, hi = max_controls;  // lo fails (or is below the least), hi fits
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (auto s = fit_spline(q, i, j, mid, tol)) {
      best = std::move(s);
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return best;
}

// ---- covering one piece -------------------------------------------------------------------

struct Piece {
  Primitive prim;  // start/end still chain vertex indices (first_vertex, last_vertex)
  Deviation dev;
};

int cost(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::line: return 1;
    case PrimitiveKind::arc: return 2;
    case PrimitiveKind::circle: return 3;
    case PrimitiveKind::spline: return static_cast<int>(p.controls.size()) - 1;
  }
  return 1;
}

Piece make_arc(const Circle& c, const Deviation& dev, std::size_t i, std::size_t j, PrimitiveKind kind) {
  Piece out;
  out.prim.kind = kind;
  out.prim.centre = c.centre;
  out.prim.normal = c.normal;
  out.prim.radius = c.radius;
  out.prim.sweep = kind == PrimitiveKind::circle ? two_pi : c.sweep;
  out.prim.first_vertex = i, out.prim.last_vertex = j;
  out.dev = dev;
  return out;
}

// The furthest j (> i) for which `fits(i, j)` holds, by doubling then bisection; i + 1 when
// none does (callers check).
template <class Fits>
std::size_t reach(std::size_t i, std::size_t n, std::size_t first, Fits fits) {
  std::size_t good = i, step = first;
  std::size_t bad = n + 1;
  while (true) {
    const std::size_t j = std::min(n, i + step);
    if (j <= good) break;
    if (fits(i, j)) {
      good = j;
      if (j == n) return n;
      step *= 2;
    } else {
      bad = j;
      break;
    }
  }
  while (bad - good > 1 && good >= i + first) {
    const std::size_t mid = good + (bad - good) / 2;
    if (fits(i, mid)) good = mid;
    else bad = mid;
  }
  return good;
}

std::vector<Piece> cover_open(const Chain& p, const FitParams& params) {
  const double tol = params.tolerance;
  const std::size_t n = p.size() - 1;
  std::vector<Piece> out;
  std::size_t i = 0;
  while (i < n) {
    const std::size_t jl = reach(i, n, 1, [&](std::size_t a, std::size_t b) { return fit_line(p, a, b, tol).has_value(); });
    const std::size_t ja = reach(i, n, 2, [&](std::size_t a, std::size_t b) { return fit_arc(p, a, b, tol).has_value(); });
    if (ja > std::max(jl, i + 1)) {
      const auto arc = fit_arc(p, i, ja, tol);
      out.push_back(make_arc(arc->first, arc->second, i, ja, PrimitiveKind::arc));
      i = ja;
    } else {
      const std::size_t j = std::max(jl, i + 1);
      Piece line;
      line.prim.kind = PrimitiveKind::line;
      line.prim.first_vertex = i, line.prim.last_vertex = j;
      if (auto d = fit_line(p, i, j, tol)) line.dev = *d;  // i + 1 == j: nothing between
      out.push_back(line);
      i = j;
    }
  }
  // Runs of primitives that one spline covers with fewer free points become that spline.
  constexpr std::size_t longest_run = 24;
  std::vector<Piece> merged;
  for (std::size_t a = 0; a < out.size();) {
    std::optional<Spline> best;
    std::size_t best_b = a;
    int run_cost = cost(out[a].prim);
    for (std::size_t b = a + 1; b < out.size() && b - a < longest_run; ++b) {
      run_cost += cost(out[b].prim);
      if (auto s = fewest_spline(p, out[a].prim.first_vertex, out[b].prim.last_vertex,
                                 std::min(params.max_spline_controls, run_cost), tol))
        if (static_cast<int>(s->controls.size()) - 1 < run_cost) best = std::move(s), best_b = b;
    }
    if (!best) {
      merged.push_back(out[a++]);
      continue;
    }
    Piece sp;
    sp.prim.kind = PrimitiveKind::spline;
    sp.prim.degree = degree;
    sp.prim.controls = std::move(best->controls);
    sp.prim.knots = std::move(best->knots);
    sp.prim.first_vertex = out[a].prim.first_vertex;
    sp.prim.last_vertex = out[best_b].prim.last_vertex;
    sp.dev = best->dev;
    merged.push_back(std::move(sp));
    a = best_b + 1;
  }
  return merged;
}

double turning(const Chain& p, std::size_t k) {  // p closed: p[n] == p[0]
  const std::size_t n = p.size() - 1;
  const Vec3 a = p[(k + n - 1) % n], b = p[k], c = p[(k + 1) % n];
  const Vec3 u = b - a, v = c - b;
  if (u.norm() == 0 || v.norm() == 0) return 0.0;
  return std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
}

// A closed loop: one circle, or the cover from the start (among a few: the sharpest corner,
// eight evenly spaced vertices) that needs the fewest primitives. Returns the start used.
std::pair<std::vector<Piece>, std::size_t> cover_closed(const Chain& p, const FitParams& params) {
  if (auto c = fit_circle(p, params.tolerance)) {
    std::vector<Piece> one{make_arc(c->first, c->second, 0, p.size() - 1, PrimitiveKind::circle)};
    return {one, 0};
  }
  const std::size_t n = p.size() - 1;
  std::vector<std::size_t> starts;
  std::size_t corner = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (turning(p, k) > turning(p, corner)) corner = k;
  starts.push_back(corner);
  for (std::size_t k = 0; k < 8; ++k) starts.push_back(k * n / 8);
  std::sort(starts.begin() + 1, starts.end());
  starts.erase(std::unique(starts.begin() + 1, starts.end()), starts.end());
  std::vector<Piece> best;
  std::size_t best_start = 0;
  double best_dev = 0.0;
  for (std::size_t s : starts) {
    Chain r(p.size());
    for (std::size_t k = 0; k <= n; ++k) r[k] = p[(s + k) % n];
    std::vector<Piece> cover = cover_open(r, params);
    double dev = 0.0;
    for (const Piece& pc : cover) dev = std::max(dev, pc.dev.max);
    if (best.empty() || cover.size() < best.size() || (cover.size() == best.size() && dev < best_dev))
      best = std::move(cover), best_start = s, best_dev = dev;
  }
  return {best, best_start};
}


// The line a run makes near one of its ends: PCA over the vertices between `skip` and
// `reach` (arc length) from that end. False when fewer than 3 vertices lie there.
bool end_line(const std::vector<Vec3>& where, const std::vector<std::uint32_t>& v, bool from_back, double skip,
              double reach_len, Vec3& centre, Vec3& direction) {
  std::vector<Vec3> zone;
  double len = 0.0;
  const std::size_t n = v.size();
  for (std::size_t k = 1; k < n; ++k) {
    const Vec3& a = where[v[from_back ? n - k : k - 1]];
    const Vec3& b = where[v[from_back ? n - 1 - k : k]];
    len += (b - a).norm();
    if (len > reach_len) break;
    if (len >= skip) zone.push_back(b);
  }
  if (zone.size() < 3) return false;
  centre = Vec3::Zero();
  for (const Vec3& p : zone) centre += p;
  centre /= static_cast<double>(zone.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : zone) cov += (p - centre) * (p - centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  direction = eig.eigenvectors().col(2);
  return true;
}

}  // namespace

const char* to_string(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::line: return "line";
    case PrimitiveKind::arc: return "arc";
    case PrimitiveKind::circle: return "circle";
    case PrimitiveKind::spline: return "spline";
  }
  return "line";
}

std::size_t FitResult::primitive_count() const {
  std::size_t n = 0;
  for (const FittedCurve& c : curves) n += c.primitives.size();
  return n;
}

std::size_t FitResult::primitive_count(PrimitiveKind kind) const {
  std::size_t n = 0;
  for (const FittedCurve& c : curves)
    for (const Primitive& p : c.primitives) n += p.kind == kind;
  return n;
}

double fit_tolerance(const Curves& curves, double s, double noise) {
  if (s > 0) return 3.0 * s + 2.0 * std::max(0.0, noise);
  if (curves.spacing > 0) return 3.0 * curves.spacing;
  std::vector<double> lengths;
  for (const Curve& c : curves.curves) {
    const std::size_t n = c.vertices.size();
    for (std::size_t k = 0; k + 1 < n + (c.closed ? 1 : 0); ++k) {
      const double l = (curves.positions.at(c.vertices[(k + 1) % n]) - curves.positions.at(c.vertices[k])).norm();
      if (l > 0) lengths.push_back(l);
    }
  }
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  return 2.0 * lengths[lengths.size() / 2];
}

FitResult fit_curves(const Curves& curves, const FitParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(params.tolerance > 0) || !std::isfinite(params.tolerance))
    throw std::invalid_argument("fit_curves: the tolerance must be > 0");
  if (params.max_spline_controls < degree + 1)
    throw std::invalid_argument("fit_curves: max_spline_controls must be at least 4");
  // Vertices at the same position are one vertex.
  std::map<std::tuple<double, double, double>, std::uint32_t> ids;
  std::vector<std::uint32_t> weld(curves.positions.size());
  std::vector<Vec3> where;
  for (std::size_t v = 0; v < curves.positions.size(); ++v) {
    const Vec3& p = curves.positions[v];
    auto [it, added] = ids.try_emplace({p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(where.size()));
    if (added) where.push_back(p);
    weld[v] = it->second;
  }
  struct Walk { std::vector<std::uint32_t> v; bool closed; CurveKind kind; std::size_t source; };
  std::vector<Walk> walks;
  std::vector<std::uint32_t> degree_of(where.size(), 0);
  for (std::size_t ci = 0; ci < curves.curves.size(); ++ci) {
    const Curve& c = curves.curves[ci];
    Walk w{{}, c.closed, c.kind, ci};
    for (std::uint32_t v : c.vertices) {
      if (v >= weld.size()) throw std::invalid_argument("fit_curves: vertex index out of range");
      if (w.v.empty() || w.v.back() != weld[v]) w.v.push_back(weld[v]);
    }
    if (w.closed && w.v.size() > 1 && w.v.front() == w.v.back()) w.v.pop_back();
    if (w.v.size() < 2) continue;
    if (w.v.size() < 3) w.closed = false;
    const std::size_t edges = w.v.size() - 1 + (w.closed ? 1 : 0);
    for (std::size_t k = 0; k < edges; ++k) {
      ++degree_of[w.v[k]];
      ++degree_of[w.v[(k + 1) % w.v.size()]];
    }
    walks.push_back(std::move(w));
  }
  // Pieces: runs between vertices of degree != 2; a closed walk without one stays a loop.
  struct Run { std::vector<std::uint32_t> v; bool loop; CurveKind kind; std::size_t source; };
  std::vector<Run> runs;
  for (Walk& w : walks) {
    std::vector<std::uint32_t> v = w.v;
    if (w.closed) {
      const auto it = std::find_if(v.begin(), v.end(), [&](std::uint32_t x) { return degree_of[x] != 2; });
      if (it == v.end()) {
        runs.push_back({v, true, w.kind, w.source});
        continue;
      }
      std::rotate(v.begin(), it, v.end());
      v.push_back(v.front());
    }
    std::vector<std::uint32_t> cur{v[0]};
    for (std::size_t k = 1; k < v.size(); ++k) {
      cur.push_back(v[k]);
      if ((degree_of[v[k]] != 2 || k + 1 == v.size()) && cur.size() >= 2) {
        // A run from a junction back to itself stays open (starting and ending there): its
        // primitives then end at that one shared point.
        runs.push_back({cur, false, w.kind, w.source});
        cur = {v[k]};
      }
    }
  }
  // Junctions where three or more curves meet: the method places them a few s off the
  // corner, and each curve bends towards them over its last few vertices (a hook the cube's
  // edges show, 2 to 4 s). Each junction moves to the point nearest (least squares) the lines
  // its curves make just beyond the hook, and the hook's vertices (within `skip` of the end)
  // are dropped, so that a straight edge stays one line.
  if (params.relocate_junctions) {
    const double skip = 3.0 * params.tolerance, reach_len = 15.0 * params.tolerance;
    std::vector<Eigen::Matrix3d> normal(where.size(), Eigen::Matrix3d::Zero());
    std::vector<Vec3> rhs(where.size(), Vec3::Zero());
    std::vector<int> lines(where.size(), 0);
    for (const Run& r : runs) {
      if (r.loop) continue;
      for (bool back : {false, true}) {
        const std::uint32_t j = back ? r.v.back() : r.v.front();
        if (degree_of[j] < 3) continue;
        Vec3 c, d;
        if (!end_line(where, r.v, back, skip, reach_len, c, d)) continue;
        const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - d * d.transpose();
        normal[j] += proj;
        rhs[j] += proj * c;
        ++lines[j];
      }
    }
    std::vector<Vec3> moved = where;
    std::vector<bool> did_move(where.size(), false);
    for (std::size_t j = 0; j < where.size(); ++j) {
      if (lines[j] < 2) continue;
      const double w = 1e-3;  // keeps the point where it was along directions no line fixes
      const Vec3 x = (normal[j] + w * Eigen::Matrix3d::Identity()).ldlt().solve(rhs[j] + w * where[j]);
      if (x.allFinite() && (x - where[j]).norm() < 10.0 * params.tolerance) moved[j] = x, did_move[j] = true;
    }
    for (Run& r : runs) {
      if (r.loop) continue;
      std::vector<std::uint32_t>& v = r.v;
      // Arc length of every vertex from each end, on the positions as detected.
      std::vector<double> from_front(v.size(), 0.0);
      for (std::size_t k = 1; k < v.size(); ++k) from_front[k] = from_front[k - 1] + (where[v[k]] - where[v[k - 1]]).norm();
      const double total = from_front.back();
      if (total < 4.0 * skip) continue;  // too short to tell a hook from the curve
      std::vector<std::uint32_t> kept{v.front()};
      for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        const bool near_front = did_move[v.front()] && from_front[k] < skip;
        const bool near_back = did_move[v.back()] && total - from_front[k] < skip;
        if (!near_front && !near_back) kept.push_back(v[k]);
      }
      kept.push_back(v.back());
      v = std::move(kept);
    }
    where = std::move(moved);
  }
  FitResult out;
  out.tolerance = params.tolerance;
  std::vector<std::int64_t> point_of(where.size(), -1);
  const auto shared = [&](std::uint32_t v) {
    if (point_of[v] < 0) {
      point_of[v] = static_cast<std::int64_t>(out.points.size());
      out.points.push_back(where[v]);
    }
    return static_cast<std::uint32_t>(point_of[v]);
  };
  for (const Run& r : runs)
    if (!r.loop) shared(r.v.front()), shared(r.v.back());
  out.junctions = out.points.size();
  for (const Run& r : runs) {
    Chain p;
    for (std::uint32_t v : r.v) p.push_back(where[v]);
    if (r.loop) p.push_back(p.front());
    std::vector<Piece> cover;
    std::size_t start = 0;
    if (r.loop) std::tie(cover, start) = cover_closed(p, params);
    else cover = cover_open(p, params);
    const std::size_t n = p.size() - 1;
    FittedCurve fc;
    fc.kind = r.kind;
    fc.closed = r.loop || r.v.front() == r.v.back();
    fc.source = r.source;
    fc.vertices = r.loop ? n : n + 1;
    Deviation total;
    std::uint32_t first_point = 0;
    for (std::size_t k = 0; k < cover.size(); ++k) {
      Piece& pc = cover[k];
      Primitive prim = std::move(pc.prim);
      const auto chain_vertex = [&](std::size_t i) { return r.v[r.loop ? (start + i) % n : i]; };
      if (prim.kind == PrimitiveKind::circle) {
        Vec3 v = p[0] - prim.centre;
        v -= v.dot(prim.normal) * prim.normal;
        out.points.push_back(prim.centre + prim.radius * v.normalized());
        prim.start = prim.end = static_cast<std::uint32_t>(out.points.size() - 1);
      } else {
        const std::size_t j = prim.last_vertex;
        const auto fresh = [&](std::size_t c) {
          out.points.push_back(where[chain_vertex(c)]);
          return static_cast<std::uint32_t>(out.points.size() - 1);
        };
        if (k == 0) {
          prim.start = r.loop ? fresh(0) : shared(chain_vertex(0));
          first_point = prim.start;
        } else {
          prim.start = fc.primitives.back().end;
        }
        if (k + 1 < cover.size()) prim.end = fresh(j);
        else prim.end = r.loop ? first_point : shared(chain_vertex(n));
      }
      prim.first_vertex = r.loop ? (start + prim.first_vertex) % n : prim.first_vertex;
      prim.last_vertex = r.loop ? (start + prim.last_vertex) % n : prim.last_vertex;
      prim.max_deviation = pc.dev.max;
      prim.rms_deviation = pc.dev.count ? std::sqrt(pc.dev.sum_sq / static_cast<double>(pc.dev.count)) : 0.0;
      total.max = std::max(total.max, pc.dev.max);
      total.sum_sq += pc.dev.sum_sq;
      fc.primitives.push_back(std::move(prim));
    }
    fc.max_deviation = total.max;
    fc.rms_deviation = fc.vertices ? std::sqrt(total.sum_sq / static_cast<double>(fc.vertices)) : 0.0;
    out.curves.push_back(std::move(fc));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

Vec3 point_at(const Primitive& prim, const std::vector<Vec3>& points, double t) {
  switch (prim.kind) {
    case PrimitiveKind::line: return points[prim.start] + t * (points[prim.end] - points[prim.start]);
    case PrimitiveKind::arc:
    case PrimitiveKind::circle: {
      Vec3 e1 = points[prim.start] - prim.centre;
      e1 -= e1.dot(prim.normal) * prim.normal;
      e1.normalize();
      const Vec3 e2 = prim.normal.cross(e1);
      const double a = t * prim.sweep;
      return prim.centre + prim.radius * (std::cos(a) * e1 + std::sin(a) * e2);
    }
    case PrimitiveKind::spline: return spline_point(prim.controls, prim.knots, std::clamp(t, 0.0, 1.0));
  }
  return points[prim.start];
}

Curves sample_fit(const FitResult& result, double step, double spacing) {
  Curves out;
  out.spacing = spacing;
  out.positions = result.points;
  for (const FittedCurve& fc : result.curves) {
    Curve c;
    c.kind = fc.kind;
    c.closed = fc.closed;
    for (const Primitive& prim : fc.primitives) {
      double length = 0.0;
      int pieces = 1;
      if (prim.kind == PrimitiveKind::line) {
        length = (result.points[prim.end] - result.points[prim.start]).norm();
      } else if (prim.kind == PrimitiveKind::spline) {
        for (int k = 0; k < 64; ++k)
          length += (point_at(prim, result.points, (k + 1) / 64.0) - point_at(prim, result.points, k / 64.0)).norm();
      } else {
        length = prim.radius * prim.sweep;
        pieces = static_cast<int>(std::ceil(prim.sweep / (5.0 * std::numbers::pi / 180.0)));
      }
      if (step > 0) pieces = std::max(pieces, static_cast<int>(std::min(1e5, std::ceil(length / step))));
      if (c.vertices.empty() || c.vertices.back() != prim.start) c.vertices.push_back(prim.start);
      for (int k = 1; k < pieces; ++k) {
        out.positions.push_back(point_at(prim, result.points, static_cast<double>(k) / pieces));
        c.vertices.push_back(static_cast<std::uint32_t>(out.positions.size() - 1));
      }
      c.vertices.push_back(prim.end);
    }
    if (c.closed && c.vertices.size() > 1 && c.vertices.back() == c.vertices.front()) c.vertices.pop_back();
    if (c.vertices.size() < 3) c.closed = false;
    out.curves.push_back(std::move(c));
  }
  return out;
}

}  // namespace sharplines
