// `sharplines sample MESH -o CLOUD.ply --gt GT.obj`: a triangle mesh (a CAD part) sampled into
// bare points, with the exact ground truth of its creases and open boundary.
#include "commands.hpp"
#include "output_paths.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"
#include "sharplines/mesh.hpp"
#include "sharplines/mesh_sample.hpp"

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
};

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

  const TriangleMesh mesh = read_mesh(a.mesh);
  MeshSample s;
  try {
    s = sample_mesh(mesh, o);
  } catch (const InputError& e) {
    // The options are checked: what is left is the mesh's problem (nothing left after repair).
    throw InputError(a.mesh, e.reason());
  }
  const MeshRepair& r = s.repair;
  std::printf("%s: %zu triangles, %zu vertices read; welded %zu coincident vertices, dropped %zu degenerate and "
              "%zu duplicate triangles, %zu unused vertices; %zu triangles, %zu vertices, area %.6g\n",
              a.mesh.c_str(), mesh.triangles.size(), mesh.positions.size(), r.welded_vertices,
              r.degenerate_triangles, r.duplicate_triangles, r.unused_vertices, s.triangles, s.vertices, s.area);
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
  cmd->add_option("--noise", args->noise, "isotropic Gaussian noise, sigma per coordinate in s (mean nearest-neighbour distance)");
  cmd->add_option("--seed", args->seed, "random seed (same seed, same cloud)");
  cmd->add_option("--sampling", args->sampling, "uniform (by area), or scanner (density stripes varying 3x)");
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
