// scan_mesh: a scanner's views of a mesh, ray-cast with Embree (Debian's libembree-dev), and the
// ground truth restricted to what they saw. scan.hpp says what is simulated.
//
// Embree rather than a BVH of our own: it is packaged, fast (millions of rays a second on one
// core) and exact enough (float, like the working coordinates). Every ray's mask is set to all
// ones: Debian's Embree is built with ray masks, and a ray whose mask is left 0 hits nothing.
// Embree is loaded (dlopen) the first time a scan is made, not linked: its 44 MB library (and
// TBB's) would otherwise be mapped at every start of the tool, which then could not run under
// a small ulimit -v (tests/e2e/test_exit_codes.cpp), for a feature most runs never use.
#include "sharplines/scan.hpp"

#include "sharplines/error.hpp"
#include "sharplines/spacing.hpp"

#include "core/point_tree.hpp"
#include "synth/detail.hpp"
#include "synth/shadow_borders.hpp"

#include <embree3/rtcore.h>

#include <dlfcn.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>

namespace sharplines {

namespace {

constexpr std::uint32_t kMiss = ~std::uint32_t{0};

// A uniform number in [0, 1) from a key (splitmix64): per-ray and per-point randomness that does
// not depend on the order rays are cast in, so the cloud is the same whatever the thread count.
double hash_uniform(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}
std::uint64_t key(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return seed * 0x100000001b3ull ^ (a << 42) ^ (b << 21) ^ c ^ (a * 0x9e3779b97f4a7c15ull);
}
double hash_normal(std::uint64_t k) {  // Box-Muller on two hashed uniforms
  const double u1 = 1.0 - hash_uniform(k), u2 = hash_uniform(k ^ 0x5851f42d4c957f2dull);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// The Embree functions scan_mesh calls, from libembree3.so.3 (Debian's libembree3-3).
struct EmbreeApi {
  decltype(&::rtcNewDevice) newDevice;
  decltype(&::rtcReleaseDevice) releaseDevice;
  decltype(&::rtcNewScene) newScene;
  decltype(&::rtcReleaseScene) releaseScene;
  decltype(&::rtcCommitScene) commitScene;
  decltype(&::rtcNewGeometry) newGeometry;
  decltype(&::rtcSetNewGeometryBuffer) setNewGeometryBuffer;
  decltype(&::rtcCommitGeometry) commitGeometry;
  decltype(&::rtcAttachGeometry) attachGeometry;
  decltype(&::rtcReleaseGeometry) releaseGeometry;
  decltype(&::rtcIntersect1) intersect1;
};

// Loaded once (thread-safe static); throws InputError when Embree cannot be loaded.
const EmbreeApi& embree() {
  static const EmbreeApi api = [] {
    void* lib = ::dlopen("libembree3.so.3", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      throw InputError("", std::string("the scanner simulator needs Embree 3 (Debian: libembree3-3): ") + ::dlerror());
    const auto get = [lib](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(lib, name));
      if (!fn) throw InputError("", std::string("the scanner simulator: libembree3.so.3 lacks ") + name);
    };
    EmbreeApi a{};
    get(a.newDevice, "rtcNewDevice"), get(a.releaseDevice, "rtcReleaseDevice");
    get(a.newScene, "rtcNewScene"), get(a.releaseScene, "rtcReleaseScene"), get(a.commitScene, "rtcCommitScene");
    get(a.newGeometry, "rtcNewGeometry"), get(a.setNewGeometryBuffer, "rtcSetNewGeometryBuffer");
    get(a.commitGeometry, "rtcCommitGeometry"), get(a.attachGeometry, "rtcAttachGeometry");
    get(a.releaseGeometry, "rtcReleaseGeometry"), get(a.intersect1, "rtcIntersect1");
    return a;
  }();
  return api;
}

class Scene {
 public:
  Scene(const TriangleMesh& mesh, const Vec3& centre) : rtc_(embree()), centre_(centre) {
    device_ = rtc_.newDevice(nullptr);
    if (!device_) throw std::runtime_error("Embree: cannot create a device");
    scene_ = rtc_.newScene(device_);
    RTCGeometry g = rtc_.newGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtc_.setNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(mesh.positions[i][k] - centre[k]);
    auto* t = static_cast<unsigned*>(rtc_.setNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) t[3 * f + static_cast<std::size_t>(k)] = mesh.triangles[f][static_cast<std::size_t>(k)];
    rtc_.commitGeometry(g);
    rtc_.attachGeometry(scene_, g);
    rtc_.releaseGeometry(g);
    rtc_.commitScene(scene_);
  }
  ~Scene() {
    rtc_.releaseScene(scene_);
    rtc_.releaseDevice(device_);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // The first triangle along origin + t dir (t > 0), or kMiss. Thread-safe.
  std::uint32_t cast(const Vec3& origin, const Vec3& dir, double& t) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    const Vec3 o = origin - centre_;
    rh.ray.org_x = static_cast<float>(o.x()), rh.ray.org_y = static_cast<float>(o.y()), rh.ray.org_z = static_cast<float>(o.z());
    rh.ray.dir_x = static_cast<float>(dir.x()), rh.ray.dir_y = static_cast<float>(dir.y()), rh.ray.dir_z = static_cast<float>(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = ~0u;
    rh.ray.time = 0.0f;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rtc_.intersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return kMiss;
    t = rh.ray.tfar;
    return rh.hit.primID;
  }

 private:
  const EmbreeApi& rtc_;
  Vec3 centre_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// A view's raster: rays through a square of tangent-plane offsets, `n` x `n` of them.
struct View {
  Vec3 position, forward, right, up;
  double half_angle = 0.0;  // of the bounding sphere seen from the position
  int n = 0;
  Vec3 ray(double a, double b) const { return (forward + std::tan(a) * right + std::tan(b) * up).normalized(); }
};

View make_view(const Vec3& position, const Vec3& centre, double radius) {
  View v;
  v.position = position;
  v.forward = (centre - position).normalized();
  const Vec3 helper = std::abs(v.forward.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  v.right = v.forward.cross(helper).normalized();
  v.up = v.right.cross(v.forward);
  const double range = (centre - position).norm();
  v.half_angle = std::asin(std::min(1.0, radius / range)) * 1.02;
  return v;
}

// Views spread over the sphere (a Fibonacci spiral, turned by a seeded rotation).
std::vector<Vec3> seeded_positions(int views, const Vec3& centre, double range, std::uint64_t seed) {
  const Eigen::Quaterniond turn(hash_normal(key(seed, 1, 0, 0)), hash_normal(key(seed, 2, 0, 0)),
                                hash_normal(key(seed, 3, 0, 0)), hash_normal(key(seed, 4, 0, 0)));
  const Eigen::Matrix3d rot = turn.normalized().toRotationMatrix();
  std::vector<Vec3> out;
  for (int i = 0; i < views; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / views;
    const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.push_back(centre + range * (rot * Vec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  return out;
}

struct Return {
  Vec3 p;            // clean position
  Vec3 dir;          // unit ray direction
  double t = 0.0;    // range
  double cos_incidence = 1.0;
  std::uint32_t triangle = kMiss;
};

struct Restrictor {
  const TriangleMesh& mesh;
  const std::vector<Vec3>& normal;  // per triangle, unit
  const std::vector<Return>& returns;
  double radius;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edge_triangles;
  std::map<std::array<double, 3>, std::uint32_t> vertex_at;
  std::vector<Vec3> hit_points;
  PointsAdaptor adaptor{};
  std::unique_ptr<PointTree> tree;

  Restrictor(const TriangleMesh& m, const std::vector<Vec3>& n, const std::vector<Return>& r, double rad)
      : mesh(m), normal(n), returns(r), radius(rad) {
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = mesh.triangles[f][static_cast<std::size_t>(k)], b = mesh.triangles[f][static_cast<std::size_t>((k + 1) % 3)];
        edge_triangles[synth_detail::edge_key(a, b)].push_back(f);
      }
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i)
      vertex_at[{mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z()}] = i;
    for (const Return& ret : returns) hit_points.push_back(ret.p);
    adaptor.pts = hit_points;
    tree = std::make_unique<PointTree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    if (!hit_points.empty()) tree->buildIndex();
  }
  std::uint32_t vertex(const Vec3& p) const {
    const auto it = vertex_at.find({p.x(), p.y(), p.z()});
    return it == vertex_at.end() ? kMiss : it->second;
  }

  // Which sides of the edge's faces have returns near x: bit i for the i-th triangle's face.
  unsigned seen_sides(const Vec3& x, const std::vector<std::uint32_t>& sides) const {
    if (hit_points.empty()) return 0;
    std::vector<std::pair<std::uint32_t, double>> found;
    tree->radiusSearch(x.data(), radius * radius, found, nanoflann::SearchParams(32, 0.0f, false));
    const double cone = std::cos(20.0 * std::numbers::pi / 180.0);
    unsigned seen = 0;
    for (const auto& item : found) {
      const Vec3& nh = normal[returns[item.first].triangle];
      std::size_t best = 0;
      double best_dot = -1.0;
      for (std::size_t i = 0; i < sides.size(); ++i) {
        const double d = std::abs(nh.dot(normal[sides[i]]));
        if (d > best_dot) best_dot = d, best = i;
      }
      if (best_dot >= cone) seen |= 1u << std::min<std::size_t>(best, 31);
    }
    return seen;
  }

  // What a point of the ground-truth segment a-b is, as the views saw it.
  CurveKind status(const Vec3& x, CurveKind kind, const std::vector<std::uint32_t>* sides) const {
    if (!sides) return CurveKind::ambiguous;  // not a mesh edge (cannot happen): score it neither way
    const unsigned seen = seen_sides(x, *sides);
    if (kind == CurveKind::ambiguous) return CurveKind::ambiguous;
    if (kind == CurveKind::border) return seen ? CurveKind::border : CurveKind::ambiguous;
    const int count = std::popcount(seen);
    if (count >= 2) return CurveKind::sharp;
    return count == 1 ? CurveKind::border : CurveKind::ambiguous;
  }

  Curves restrict(const Curves& gt, double step) const {
    Curves out;
    out.spacing = gt.spacing;
    std::map<std::array<double, 3>, std::uint32_t> index;
    const auto add = [&](const Vec3& p) {
      const auto [it, fresh] = index.try_emplace({p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(out.positions.size()));
      if (fresh) out.positions.push_back(p);
      return it->second;
    };
    for (const Curve& c : gt.curves) {
      std::vector<std::uint32_t> vs = c.vertices;
      if (c.closed && vs.size() >= 3) vs.push_back(vs.front());
      std::vector<Curve> pieces;
      Curve piece;
      bool started = false;
      for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
        const Vec3 &a = gt.positions[vs[k]], &b = gt.positions[vs[k + 1]];
        const std::uint32_t va = vertex(a), vb = vertex(b);
        const auto found = va == kMiss || vb == kMiss ? edge_triangles.end() : edge_triangles.find(synth_detail::edge_key(va, vb));
        const std::vector<std::uint32_t>* sides = found == edge_triangles.end() ? nullptr : &found->second;
        const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        if (!started) piece.vertices = {add(a)};
        for (int j = 0; j < m; ++j) {
          const double f = (j + 0.5) / m;
          const CurveKind s = status(a + f * (b - a), c.kind, sides);
          if (!started) piece.kind = s, started = true;
          if (s != piece.kind) {  // cut halfway between this sample and the one before
            const std::uint32_t cut = add(a + (j / static_cast<double>(m)) * (b - a));
            if (piece.vertices.back() != cut) piece.vertices.push_back(cut);
            pieces.push_back(piece);
            piece.vertices = {cut};
            piece.kind = s;
          }
        }
        piece.vertices.push_back(add(b));
      }
      pieces.push_back(piece);
      if (pieces.size() == 1 && c.closed) {  // unchanged: closed as it was
        pieces[0].vertices.pop_back();
        pieces[0].closed = true;
      } else if (c.closed && pieces.size() > 1 && pieces.front().kind == pieces.back().kind) {
        Curve& last = pieces.back();  // the cut closed curve's last piece continues its first
        last.vertices.insert(last.vertices.end(), pieces.front().vertices.begin() + 1, pieces.front().vertices.end());
        pieces.erase(pieces.begin());
      }
      for (Curve& p : pieces)
        if (p.vertices.size() >= 2) out.curves.push_back(std::move(p));
    }
    return out;
  }
};

}  // namespace

void check_scan_options(const ScanOptions& o) {
  const auto refuse = [](const std::string& what) { throw InputError("", what); };
  if (o.positions.empty() && (o.views < 1 || o.views > 64))
    refuse("--scan must be between 1 and 64 views (got " + std::to_string(o.views) + ")");
  if (o.positions.size() > 64) refuse("at most 64 scanner positions (got " + std::to_string(o.positions.size()) + ")");
  for (const Vec3& p : o.positions)
    if (!p.allFinite()) refuse("a scanner position has a non-finite coordinate");
  if (o.points < 10) refuse("--points must be at least 10 (got " + std::to_string(o.points) + ")");
  if (!(o.distance > 1.0) || !std::isfinite(o.distance))
    refuse("--scan-distance must be above 1 (bounding radii; got " + std::to_string(o.distance) + ")");
  if (!(o.range_noise >= 0.0) || !std::isfinite(o.range_noise))
    refuse("--range-noise must be a finite number >= 0 (got " + std::to_string(o.range_noise) + ")");
  if (!(o.mixed_pixels >= 0.0 && o.mixed_pixels <= 0.2))
    refuse("--mixed-pixels must be between 0 and 0.2 (got " + std::to_string(o.mixed_pixels) + ")");
  if (!(o.misregistration >= 0.0) || !std::isfinite(o.misregistration))
    refuse("--misregistration must be a finite number >= 0 (got " + std::to_string(o.misregistration) + ")");
  if (!(o.max_incidence_deg > 0.0 && o.max_incidence_deg < 90.0))
    refuse("--max-incidence must be between 0 and 90 degrees, exclusive (got " + std::to_string(o.max_incidence_deg) + ")");
}

ScanResult scan_mesh(const TriangleMesh& input, const ScanOptions& o) {
  check_scan_options(o);
  ScanResult out;
  MeshSample& sample = out.sample;
  RepairedMesh repaired;
  const TriangleMesh& mesh = synth_detail::repair_for_sampling(input, repaired, sample);
  MeshFeatures features = mesh_feature_curves(mesh, o.creases);  // first: it checks the angles

  Vec3 lo = mesh.positions[0], hi = lo;
  for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec3 centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-300);
  std::vector<Vec3> normal(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const Vec3 a = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    sample.area += 0.5 * a.norm();
    normal[f] = a.normalized();
  }
  if (!std::isfinite(sample.area)) throw InputError("", "no finite surface area (coordinates too large)");

  out.positions = o.positions.empty() ? seeded_positions(o.views, centre, o.distance * radius, o.seed) : o.positions;
  std::vector<View> views;
  for (const Vec3& p : out.positions) {
    if ((p - centre).norm() <= radius * 1.0001)
      throw InputError("", "a scanner position lies inside the part's bounding sphere");
    views.push_back(make_view(p, centre, radius));
  }
  const Scene scene(mesh, centre);
  const double cos_max = std::cos(o.max_incidence_deg * std::numbers::pi / 180.0);
  const auto cast = [&](const View& v, double a, double b, Return& r) {
    r.dir = v.ray(a, b);
    r.triangle = scene.cast(v.position, r.dir, r.t);
    if (r.triangle == kMiss) return false;
    r.cos_incidence = std::abs(r.dir.dot(normal[r.triangle]));
    if (r.cos_incidence < cos_max) {
      r.triangle = kMiss;
      return false;
    }
    r.p = v.position + r.t * r.dir;
    return true;
  };

  // The step: a coarse raster per view gives each view's share of rays that return; one step
  // for all views then gives about o.points returns in all.
  constexpr int coarse = 64;
  double weighted = 0.0;
  for (const View& v : views) {
    int hits = 0;
    for (int i = 0; i < coarse; ++i)
      for (int j = 0; j < coarse; ++j) {
        Return r;
        hits += cast(v, v.half_angle * (2.0 * (i + 0.5) / coarse - 1.0), v.half_angle * (2.0 * (j + 0.5) / coarse - 1.0), r);
      }
    weighted += hits / double(coarse * coarse) * 4.0 * v.half_angle * v.half_angle;
  }
  if (weighted <= 0.0) throw InputError("", "no ray of the scanner hits the mesh");
  out.angular_step = std::sqrt(weighted / static_cast<double>(o.points));
  const double step = out.angular_step;

  // The rasters, each pixel's return (or miss); rows in parallel, the same result whatever the
  // number of threads (the jitter is a hash of the pixel).
  std::vector<std::vector<Return>> rasters(views.size());
  for (std::size_t vi = 0; vi < views.size(); ++vi) {
    View& v = views[vi];
    // At most 4096 x 4096 rays a view (a few seconds): a part that returns from few rays (a
    // tiny --max-incidence) gets fewer points than asked rather than an endless run.
    v.n = std::clamp(static_cast<int>(std::ceil(2.0 * v.half_angle / step)), 1, 4096);
    std::vector<Return>& raster = rasters[vi];
    raster.assign(static_cast<std::size_t>(v.n) * static_cast<std::size_t>(v.n), Return{});
#pragma omp parallel for schedule(dynamic, 4)
    for (int i = 0; i < v.n; ++i)
      for (int j = 0; j < v.n; ++j) {
        const std::uint64_t k = key(o.seed, vi + 1, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j));
        const double a = -v.half_angle + (i + 0.5 + 0.1 * (hash_uniform(k) - 0.5)) * step;
        const double b = -v.half_angle + (j + 0.5 + 0.1 * (hash_uniform(k ^ 0xabcdefull) - 0.5)) * step;
        cast(v, a, b, raster[static_cast<std::size_t>(i) * static_cast<std::size_t>(v.n) + static_cast<std::size_t>(j)]);
      }
  }
  std::vector<Return> clean;
  std::vector<std::uint32_t> clean_view;
  std::vector<std::uint8_t> seen_triangle(mesh.triangles.size(), 0);
  for (std::size_t vi = 0; vi < views.size(); ++vi)
    for (const Return& r : rasters[vi])
      if (r.triangle != kMiss) clean.push_back(r), clean_view.push_back(static_cast<std::uint32_t>(vi)), seen_triangle[r.triangle] = 1;
  if (clean.size() < 10) throw InputError("", "the scanner's rays hit the mesh " + std::to_string(clean.size()) + " times; at least 10 needed");
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    if (seen_triangle[f]) {
      const auto& t = mesh.triangles[f];
      out.seen_area += 0.5 * (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]).norm();
    }
  {
    std::vector<Vec3> p(clean.size());
    for (std::size_t i = 0; i < clean.size(); ++i) p[i] = clean[i].p;
    sample.spacing = mean_nearest_neighbour_distance(p);
  }
  const double s = sample.spacing;

  // Mixed pixels: where a return's raster neighbour misses, or returns from much farther (a
  // depth jump of more than 8 pixel footprints), a beam straddling the silhouette returns a
  // depth between the two, along a ray between the two pixels'.
  struct Jump {
    std::size_t view;
    Vec3 dir;
    double near_t, far_t, cos_incidence;
  };
  std::vector<Jump> jumps;
  if (o.mixed_pixels > 0.0)
    for (std::size_t vi = 0; vi < views.size(); ++vi) {
      const View& v = views[vi];
      const std::vector<Return>& raster = rasters[vi];
      const auto at = [&](int i, int j) -> const Return& { return raster[static_cast<std::size_t>(i) * static_cast<std::size_t>(v.n) + static_cast<std::size_t>(j)]; };
      for (int i = 0; i < v.n; ++i)
        for (int j = 0; j < v.n; ++j) {
          const Return& r = at(i, j);
          if (r.triangle == kMiss) continue;
          for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
            const int ni = i + di, nj = j + dj;
            if (ni < 0 || nj < 0 || ni >= v.n || nj >= v.n) continue;
            const Return& q = at(ni, nj);
            const double footprint = step * r.t;
            // Behind the silhouette: a farther surface, or nothing (a trail of 30 spacings).
            const double far_t = q.triangle == kMiss ? r.t + 30.0 * s : q.t;
            if (far_t - r.t < 8.0 * footprint) continue;
            const double a = -v.half_angle + (i + 0.5 + 0.5 * di) * step, b = -v.half_angle + (j + 0.5 + 0.5 * dj) * step;
            jumps.push_back({vi, v.ray(a, b), r.t, far_t, r.cos_incidence});
          }
        }
    }
  const std::size_t mixed_wanted = static_cast<std::size_t>(std::llround(o.mixed_pixels * static_cast<double>(clean.size())));

  // The points: each clean return with its range noise, then the mixed pixels, then each view's
  // misregistration.
  std::vector<Vec3>& pts = sample.cloud.points;
  const double cap = 4.0;  // noise grows as 1 / cos(incidence), at most 4x
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const Return& r = clean[i];
    const double sigma = o.range_noise * s * std::min(cap, 1.0 / r.cos_incidence);
    pts.push_back(r.p + (sigma > 0 ? sigma * hash_normal(key(o.seed, 100, i, 0)) : 0.0) * r.dir);
    out.view.push_back(clean_view[i]);
    out.mixed.push_back(0);
  }
  for (std::size_t m = 0; m < mixed_wanted && !jumps.empty(); ++m) {
    const Jump& jmp = jumps[static_cast<std::size_t>(hash_uniform(key(o.seed, 200, m, 0)) * static_cast<double>(jumps.size())) % jumps.size()];
    const double w = hash_uniform(key(o.seed, 201, m, 0));
    const double t = jmp.near_t + w * (jmp.far_t - jmp.near_t);
    const double sigma = o.range_noise * s * std::min(cap, 1.0 / jmp.cos_incidence);
    pts.push_back(views[jmp.view].position + (t + (sigma > 0 ? sigma * hash_normal(key(o.seed, 202, m, 0)) : 0.0)) * jmp.dir);
    out.view.push_back(static_cast<std::uint32_t>(jmp.view));
    out.mixed.push_back(1);
  }
  if (o.misregistration > 0.0)
    for (std::size_t vi = 1; vi < views.size(); ++vi) {  // view 0 is the reference
      const double len = o.misregistration * s;
      const Vec3 shift = Vec3(hash_normal(key(o.seed, 300, vi, 0)), hash_normal(key(o.seed, 300, vi, 1)),
                              hash_normal(key(o.seed, 300, vi, 2))).normalized() * len;
      const Vec3 axis = Vec3(hash_normal(key(o.seed, 301, vi, 0)), hash_normal(key(o.seed, 301, vi, 1)),
                             hash_normal(key(o.seed, 301, vi, 2))).normalized();
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(len / radius, axis).toRotationMatrix();
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (out.view[i] == vi) pts[i] = centre + rot * (pts[i] - centre) + shift;
    }

  sample.non_manifold_edges = features.non_manifold_edges;

  sample.t_junctions = features.t_junctions;
  features.curves.spacing = s;
  // 4 s: a face seen at 70 degrees has returns 3 s apart across the rays (1 / cos 70 = 2.9).
  const Restrictor restrictor(mesh, normal, clean, 4.0 * s);
  sample.ground_truth = restrictor.restrict(features.curves, 0.5 * s);
  sample.ground_truth.spacing = s;
  // The seen surface's own borders inside faces (occlusion shadows, grazing silhouettes): the
  // views' range images meshed, each raster quad's four corner triangles kept where no edge
  // spans more than 8 pixel footprints (the depth jump the mixed pixels take for a
  // silhouette). Not cut at creases: a triangle across one lies on both faces, both seen.
  std::vector<std::array<std::uint32_t, 3>> pixels;
  {
    std::uint32_t next = 0;  // clean's order: views, then pixels
    for (std::size_t vi = 0; vi < views.size(); ++vi) {
      const int n = views[vi].n;
      const std::vector<Return>& raster = rasters[vi];
      std::vector<std::uint32_t> index(raster.size(), kMiss);
      for (std::size_t k = 0; k < raster.size(); ++k)
        if (raster[k].triangle != kMiss) index[k] = next++;
      const auto continuous = [&](std::uint32_t a, std::uint32_t b) {
        const Return &ra = clean[a], &rb = clean[b];
        return (ra.p - rb.p).norm() <= 8.0 * step * std::max(ra.t, rb.t);
      };
      for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
          const auto at = [&](int di, int dj) {
            return index[static_cast<std::size_t>(i + di) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j + dj)];
          };
          const std::uint32_t q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};  // around the quad
          for (int skip = 0; skip < 4; ++skip) {  // the triangle without corner `skip`
            const std::uint32_t a = q[(skip + 1) % 4], b = q[(skip + 2) % 4], c = q[(skip + 3) % 4];
            if (a == kMiss || b == kMiss || c == kMiss) continue;
            if (continuous(a, b) && continuous(b, c) && continuous(a, c)) pixels.push_back({a, b, c});
          }
        }
    }
  }
  // The clean returns' positions: the restrictor's own copy, in clean's order.
  out.shadow_border_length = synth_detail::add_shadow_borders(mesh, sample.area, normal, restrictor.hit_points, pixels, s,
                                                              o.creases.sharp_angle, o.seed, sample.ground_truth);
  return out;
}

}  // namespace sharplines
