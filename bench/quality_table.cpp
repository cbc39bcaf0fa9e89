// Prints a markdown table of the method's quality on the generated parts: for each shape,
// noise level (in s, the mean nearest-neighbour distance of the clean cloud) and sampling,
// curve precision / recall / F1 against the exact ground truth at T = 2 s (and F1 at 1 s),
// chamfer in s, endpoints and cycles of the result, and the graph sizes per stage.
//
//   quality_table [--shapes cube,cylinders] [--noise 0,0.1,0.3] [--sampling uniform,scanner]
//                 [--smooth taubin|snap|none] [--stages] [--detail] [--no-localise] [--config JSON]
//
// --detail: a shorter table for docs/LOCALISATION.md instead: F1 at 2 s and 1 s, chamfer,
// median line-to-edge distance (s), topology of the lines, and the localisation stage's
// time and unfitted vertices. --no-localise: the pipeline without the localisation stage.
#include "sharplines/eval.hpp"
#include "sharplines/param_table.hpp"
#include "sharplines/pipeline.hpp"
#include "sharplines/synth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace sharplines;

static std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// The median distance, in s, from the predicted sharp lines (sampled every s/4, at most 2000
// samples evenly spread) to the nearest ground-truth segment (sharp or ambiguous), exact
// point-to-segment distances, as scripts/corpus_quality.py measures it on the corpus.
static double median_distance(const Curves& pred, const Curves& gt, double s) {
  std::vector<std::pair<Vec3, Vec3>> segs;
  for (const Curve& c : gt.curves) {
    if (c.kind == CurveKind::border) continue;
    const std::size_t n = c.vertices.size(), m = c.closed && n >= 3 ? n : n - 1;
    for (std::size_t i = 0; i < m && n >= 2; ++i)
      segs.emplace_back(gt.positions[c.vertices[i]], gt.positions[c.vertices[(i + 1) % n]]);
  }
  std::vector<Vec3> samples;
  for (const Curve& c : pred.curves) {
    if (c.kind != CurveKind::sharp) continue;
    const std::size_t n = c.vertices.size(), m = c.closed && n >= 3 ? n : n - 1;
    for (std::size_t i = 0; i < m && n >= 2; ++i) {
      const Vec3 a = pred.positions[c.vertices[i]], b = pred.positions[c.vertices[(i + 1) % n]];
      const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (s / 4))));
      for (int j = 0; j < k; ++j) samples.push_back(a + (b - a) * (static_cast<double>(j) / k));
    }
  }
  if (samples.empty() || segs.empty()) return NAN;
  const std::size_t count = std::min<std::size_t>(samples.size(), 2000);
  std::vector<double> d(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3& p = samples[count == 1 ? 0 : k * (samples.size() - 1) / (count - 1)];
    double best = INFINITY;
    for (const auto& [a, b] : segs) {
      const Vec3 ab = b - a;
      const double l2 = ab.squaredNorm();
      const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * ab - p).squaredNorm());
    }
    d[k] = std::sqrt(best);
  }
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(count / 2), d.end());
  return d[count / 2] / s;
}

int main(int argc, char** argv) {
  std::vector<std::string> shapes = {"cube", "cylinders", "lblock", "cone", "brick"};
  std::vector<std::string> noises = {"0", "0.1", "0.3"};
  std::vector<std::string> samplings = {"uniform", "scanner"};
  std::string smooth = "snap";
  bool stages = false, detail = false, localise = true;
  std::string config;  // --config JSON: parameters over the defaults (--config '{"localise": {"radius": 6}}')
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--shapes" && has_value) shapes = split(argv[++i]);
    else if (a == "--noise" && has_value) noises = split(argv[++i]);
    else if (a == "--sampling" && has_value) samplings = split(argv[++i]);
    else if (a == "--smooth" && has_value) smooth = argv[++i];
    else if (a == "--stages") stages = true;
    else if (a == "--detail") detail = true;
    else if (a == "--no-localise") localise = false;
    else if (a == "--config" && has_value) config = argv[++i];
    else {
      std::fprintf(stderr, "usage: quality_table [--shapes a,b] [--noise 0,0.1] [--sampling uniform,scanner] "
                           "[--smooth taubin|snap|none] [--stages] [--detail] [--no-localise] [--config JSON]\n");
      return 2;
    }
  }
  Params params = config.empty() ? Params{} : params_from_json(config, "--config");
  params.smooth.method = smooth == "snap" ? SmoothMethod::snap : smooth == "none" ? SmoothMethod::none : SmoothMethod::taubin;

  params.localise.enabled = localise;
  if (detail) {
    std::printf("| shape | sampling | noise | F1 | F1 at 1 s | chamfer | median | curves | junctions | cycles | endpoints | localise s | unfitted | detect s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  } else {
  std::printf("| shape | sampling | noise | est. noise | alpha | points | large | small | P | R | F1 | F1 at 1 s | chamfer | border F1 | endpoints | cycles | curves | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  std::vector<std::string> stage_rows;
  for (const std::string& shape : shapes)
    for (const std::string& sampling : samplings)
      for (const std::string& noise : noises) {
        SynthOptions o;
        o.noise = std::stod(noise);
        o.sampling = sampling == "scanner" ? Sampling::scanner : Sampling::uniform;
        const SynthShape s = generate_shape(shape, o);
        Report report;
        const PipelineResult result = run_pipeline(s.cloud, params, report);
        EvalOptions eval;
        eval.which = CurveKind::sharp;
        const EvalResult e = evaluate_curves(result.curves, s.ground_truth, eval);  // T = 2 s
        EvalOptions tight = eval;
        tight.tolerance = s.spacing;
        const double f1_tight = evaluate_curves(result.curves, s.ground_truth, tight).f1;
        std::string border_f1 = "-";  // only for parts with a border
        for (const Curve& c : s.ground_truth.curves)
          if (c.kind == CurveKind::border) {
            eval.which = CurveKind::border;
            char buf[16];
            std::snprintf(buf, sizeof buf, "%.3f", evaluate_curves(result.curves, s.ground_truth, eval).f1);
            border_f1 = buf;
            break;
          }
        if (detail) {
          const double localise_seconds = report.localise.seconds;
          std::printf("| %s | %s | %s | %.3f | %.3f | %.3f | %.3f | %zu | %zu | %zu | %zu | %.3f | %zu | %.2f |\n",
                      shape.c_str(), sampling.c_str(), noise.c_str(), e.f1, f1_tight, e.chamfer_s,
                      median_distance(result.curves, s.ground_truth, s.spacing), report.lines.curves,
                      report.lines.junctions, report.lines.cycles, report.lines.endpoints, localise_seconds,
                      report.localise.unfitted, report.timings.total);
          std::fflush(stdout);
          continue;
        }
        // The estimate in units of the true s, beside the true noise.
        std::printf("| %s | %s | %s | %.3f | %.1f | %zu | %zu | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %s | %zu | %zu | %zu | %.2f |\n",
                    shape.c_str(), sampling.c_str(), noise.c_str(), report.measure.noise / s.spacing,
                    report.measure.alpha_deg, s.cloud.size(),
                    report.segmentation.clusters_large, report.segmentation.clusters_small, e.precision,
                    e.recall, e.f1, f1_tight, e.chamfer_s, border_f1.c_str(), report.lines.endpoints,
                    report.lines.cycles, report.lines.curves, report.timings.total);
        std::fflush(stdout);
        if (stages) {
          std::string row = "| " + shape + " | " + sampling + " | " + noise + " |";
          for (const StageStats& st : report.stages)
            row += " " + std::to_string(st.vertices) + " / " + std::to_string(st.edges) + " |";
          stage_rows.push_back(row + " n=" + std::to_string(report.params.close.n) + " d=" +
                               std::to_string(report.params.close.d) + " |");
        }
      }
  if (stages) {
    std::printf("\n| shape | sampling | noise | G_all | G_extended | G_pruned_mst | G_pruned_branches | G_closed | G_smooth | auto n, d |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& row : stage_rows) std::printf("%s\n", row.c_str());
  }
  return 0;
}
