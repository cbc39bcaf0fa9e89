// `sharplines sample MESH -o CLOUD.ply --gt GT.obj`: a triangle mesh (a CAD part) sampled into
// bare points, with the exact ground truth of its creases and open boundary; with --scan N, as
// a scanner's N views see it (scan.hpp), the ground truth restricted to what they saw.
#include "commands.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/mesh.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/scan.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

namespace sharplines::app {

namespace {

struct SampleArgs {
  std::string mesh, output, gt, sampling = "uniform", precision = "auto";
  long long points = 50'000;
  double noise = 0.0;
  std::uint64_t seed = 1;
  double sharp_angle = 30.0, ambiguous_angle = 10.0;
  // --scan: the scanner simulator's options (ScanOptions)
  int scan = 0;
  std::string scan_positions;
  double range_noise = 0.0, mixed_pixels = 0.0, misregistration = 0.0, scan_distance = 3.0, max_incidence = 80.0;
  CLI::Option *noise_option = nullptr, *sampling_option = nullptr, *scan_option = nullptr;
};

// --scan N or --scan-positions FILE: the scan's options, checked; InputError otherwise.
ScanOptions scan_options(const SampleArgs& a) {
  if (a.noise_option->count() > 0)
    throw InputError("", "--noise is isotropic noise of uniform sampling; a scan has --range-noise (along the rays)");
  if (a.sampling_option->count() > 0) throw InputError("", "--sampling is not available with --scan (a scan has its own density)");
  ScanOptions o;
  o.views = a.scan;
  if (!a.scan_positions.empty()) {
    o.positions = read_points(a.scan_positions).points;
    if (a.scan > 0 && static_cast<std::size_t>(a.scan) != o.positions.size())
      throw InputError(a.scan_positions, "has " + std::to_string(o.positions.size()) + " positions, --scan says " +
                                             std::to_string(a.scan));
  }
  o.points = static_cast<std::size_t>(std::max<long long>(a.points, 0));
  o.range_noise = a.range_noise;
  o.mixed_pixels = a.mixed_pixels;
  o.misregistration = a.misregistration;
  o.distance = a.scan_distance;
  o.max_incidence_deg = a.max_incidence;
  o.seed = a.seed;
  o.creases = {a.sharp_angle, a.ambiguous_angle};
  check_scan_options(o);
  return o;
}

void run_sample(const SampleArgs& a) {
  MeshSampleOptions o;
  if (a.points < 10) throw InputError("", "--points must be at least 10 (got " + std::to_string(a.points) + ")");
  o.points = static_cast<std::size_t>(a.points);
  o.noise = a.noise;
  o.seed = a.seed;
  o.creases = {a.sharp_angle, a.ambiguous_angle};
  o.sampling = sampling_from_name(a.sampling);
  check_sample_options(o);
  // Every output checked before the work, never the mesh itself; written all or none.
  OutputSet outputs({a.mesh}, parse_precision(a.precision));
  outputs.add_file(a.output, {".ply"});
  if (!a.gt.empty()) outputs.add_file(a.gt, {".obj", ".ply", ".vtp"});

  const bool scanning = a.scan_option->count() > 0 || !a.scan_positions.empty();
  const ScanOptions scan = scanning ? scan_options(a) : ScanOptions{};
  const TriangleMesh mesh = read_mesh(a.mesh);
  MeshSample s;
  ScanResult scanned;
  try {
    if (scanning) {
      scanned = scan_mesh(mesh, scan);
      s = std::move(scanned.sample);
    } else {
      s = sample_mesh(mesh, o);
    }
  } catch (const InputError& e) {
    // The options are checked: what is left is the mesh's problem (nothing left after repair).
    throw InputError(a.mesh, e.reason());
  }
  const MeshRepair& r = s.repair;
  std::printf("%s: %zu triangles, %zu vertices read; welded %zu coincident vertices, dropped %zu degenerate and "
              "%zu duplicate triangles, %zu unused vertices; %zu triangles, %zu vertices, area %.6g\n",
              a.mesh.c_str(), mesh.triangles.size(), mesh.positions.size(), r.welded_vertices,
              r.degenerate_triangles, r.duplicate_triangles, r.unused_vertices, s.triangles, s.vertices, s.area);
  if (s.t_junctions > 0)
    std::printf("%s: %zu T-junctions (a border vertex inside another triangle's edge): those edges are split for the "
                "ground truth, which scores them by their angle\n",
                a.mesh.c_str(), s.t_junctions);
  if (s.non_manifold_edges > 0)
    std::fprintf(stderr,
                 "sharplines: warning: %s: %zu non-manifold edges (3 or more triangles); sharp in the ground truth "
                 "where two of their faces meet at --sharp-angle or more\n",
                 a.mesh.c_str(), s.non_manifold_edges);

  write_points_ply(a.output, s.cloud, {}, outputs.options());  // x y z only, as generate writes
  if (!a.gt.empty()) write_curves(a.gt, s.ground_truth, outputs.options());
  outputs.commit();

  auto count = [&](CurveKind k) {
    return std::count_if(s.ground_truth.curves.begin(), s.ground_truth.curves.end(),
                         [k](const Curve& c) { return c.kind == k; });
  };
  const Curves& gt = s.ground_truth;
  if (scanning) {
    const auto mixed = std::count(scanned.mixed.begin(), scanned.mixed.end(), std::uint8_t{1});
    std::printf("scan: %zu views, %.4g mrad between rays, %td mixed pixels; %.1f%% of the area seen "
                "(unseen creases: ambiguous in the ground truth); border inside faces (shadows, silhouettes) %.4f\n",
                scanned.positions.size(), 1000.0 * scanned.angular_step, mixed, 100.0 * scanned.seen_area / s.area,
                scanned.shadow_border_length);
  }
  std::printf("%zu points, s %.6g (mean nearest-neighbour distance, clean), ground truth sharp %.4f (%td curves), "
              "border %.4f (%td curves), ambiguous %.4f (%td curves)\n",
              s.cloud.size(), s.spacing, gt.length(CurveKind::sharp), count(CurveKind::sharp),
              gt.length(CurveKind::border), count(CurveKind::border), gt.length(CurveKind::ambiguous),
              count(CurveKind::ambiguous));
}

}  // namespace

void add_sample(CLI::App& app) {
  auto args = std::make_shared<SampleArgs>();
  CLI::App* cmd = app.add_subcommand("sample", "Sample a triangle mesh into a cloud with exact ground-truth lines");
  cmd->add_option("MESH", args->mesh, "triangle mesh (.off .stl .obj .ply)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "point cloud to write (.ply, x y z only)")->required();
  cmd->add_option("--gt", args->gt, "ground-truth curves to write (.obj, .ply or .vtp; groups sharp, border, ambiguous)");
  cmd->add_option("--points", args->points, "number of points (at least 10)")->capture_default_str();
  args->noise_option = cmd->add_option("--noise", args->noise, "isotropic Gaussian noise, sigma per coordinate in s (mean nearest-neighbour distance)");
  cmd->add_option("--seed", args->seed, "random seed (same seed, same cloud)");
  args->sampling_option = cmd->add_option("--sampling", args->sampling, "uniform (by area), or scanner (density stripes varying 3x)");
  args->scan_option = cmd->add_option("--scan", args->scan, "simulate a scanner: N views from seeded positions around the part, ray-cast (Embree)");
  cmd->add_option("--scan-positions", args->scan_positions, "scanner positions, one x y z per line (a point file), instead of seeded ones");
  cmd->add_option("--scan-distance", args->scan_distance, "seeded positions: range to the part's centre, in bounding radii")
      ->capture_default_str();
  cmd->add_option("--range-noise", args->range_noise, "scan: Gaussian noise along each ray, sigma in s at normal incidence, growing as 1/cos(incidence) (at most 4x)");
  cmd->add_option("--mixed-pixels", args->mixed_pixels, "scan: share of the points that are mixed pixels at silhouettes (0 to 0.2)");
  cmd->add_option("--misregistration", args->misregistration, "scan: each view but the first moved rigidly by about this, in s");
  cmd->add_option("--max-incidence", args->max_incidence, "scan: returns at a larger angle (degrees) between ray and surface are lost")
      ->capture_default_str();
  cmd->add_option("--precision", args->precision, "PLY coordinates: auto (float unless it moves a point by 1e-6 of the extent), float or double")
      ->capture_default_str();
  cmd->add_option("--sharp-angle", args->sharp_angle, "degrees: mesh edges of this dihedral angle or more are sharp")
      ->capture_default_str();
  cmd->add_option("--ambiguous-angle", args->ambiguous_angle,
                  "degrees: edges from here to --sharp-angle are ambiguous (eval neither rewards nor penalises them)")
      ->capture_default_str();
  cmd->callback([args] { run_sample(*args); });
}

}  // namespace sharplines::app
