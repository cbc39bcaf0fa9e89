// `sharplines eval PRED GT`: scores predicted lines (or sharp points) against ground truth.
#include "commands.hpp"

#include "sharplines/eval.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

namespace sharplines::app {

namespace {

struct EvalArgs {
  std::string predicted, gt, which = "all";
  double tolerance = 0.0;
  bool json = false;
};

nlohmann::json to_json(const GraphStats& s) {
  return {{"vertices", s.vertices},   {"edges", s.edges},           {"endpoints", s.endpoints},
          {"junctions", s.junctions}, {"components", s.components}, {"cycles", s.cycles}};
}

// JSON has no infinity: a distance to nothing is null.
nlohmann::json distance(double d) { return std::isfinite(d) ? nlohmann::json(d) : nlohmann::json(nullptr); }

void print_json(const EvalArgs& a, const EvalResult& r) {
  nlohmann::json j = {{"predicted_file", a.predicted},
                      {"gt_file", a.gt},
                      {"mode", r.point_mode ? "points" : "curves"},
                      {"which", a.which},
                      {"tolerance", r.tolerance},
                      {"precision", r.precision},
                      {"recall", r.recall},
                      {"f1", r.f1},
                      {"chamfer", distance(r.chamfer)},
                      {"hausdorff", distance(r.hausdorff)},
                      {"predicted_length", r.predicted_length},
                      {"gt_length", r.gt_length},
                      {"predicted_points", r.predicted_points},
                      {"ambiguous_share", r.ambiguous_share},
                      {"ground_truth", to_json(r.ground_truth)}};
  if (!r.point_mode) j["predicted"] = to_json(r.predicted);
  if (r.point_mode)
    j["ambiguous_points"] = r.ambiguous_points;
  else
    j["ambiguous_length"] = r.ambiguous_length;
  std::cout << j.dump(2) << "\n";
}

void print_table(const EvalArgs& a, const EvalResult& r) {
  // One `name = value` per line, unpadded, so `F1 = 1.0000` can be read (and grepped) as is.
  std::printf("%s vs %s (%s, GT group: %s)\n", a.predicted.c_str(), a.gt.c_str(),
              r.point_mode ? "sharp points" : "curves", a.which.c_str());
  std::printf("precision = %.4f\n", r.precision);
  std::printf("recall = %.4f\n", r.recall);
  std::printf("F1 = %.4f\n", r.f1);
  std::printf("chamfer = %.6g\n", r.chamfer);
  std::printf("hausdorff = %.6g\n", r.hausdorff);
  std::printf("tolerance = %.6g\n", r.tolerance);
  if (r.point_mode) {
    std::printf("predicted points = %zu\n", r.predicted_points);
    std::printf("ambiguous points = %zu (%.4f, not scored)\n", r.ambiguous_points, r.ambiguous_share);
  } else {
    std::printf("predicted length = %.6g\n", r.predicted_length);
    std::printf("ambiguous length = %.6g (%.4f, not scored)\n", r.ambiguous_length, r.ambiguous_share);
  }
  std::printf("GT length = %.6g\n", r.gt_length);
  if (!r.point_mode) {
    std::printf("endpoints = %zu\n", r.predicted.endpoints);
    std::printf("junctions = %zu\n", r.predicted.junctions);
    std::printf("components = %zu\n", r.predicted.components);
    std::printf("cycles = %zu\n", r.predicted.cycles);
  }
  std::fflush(stdout);
}

}  // namespace

void add_eval(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score predicted lines (or a cloud with sharp labels) against ground-truth curves");
  cmd->add_option("PRED", args->predicted,
                  "predicted lines (.obj with `l` lines, .ply with edges) or points (any point format; "
                  "a `sharp` property selects the points labelled sharp)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("GT", args->gt, "ground-truth lines (.obj or .ply)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--tol", args->tolerance, "distance tolerance T (default: 2 x the spacing recorded in GT)")
      ->check(CLI::Validator(
          [](std::string& text) {
            double v = 0;
            try {
              v = std::stod(text);
            } catch (const std::exception&) {
              return "must be a number (got '" + text + "')";
            }
            return v > 0 && std::isfinite(v) ? std::string() : "must be a positive number (got " + text + ")";
          },
          "T > 0"));
  cmd->add_flag("--json", args->json, "print the scores as JSON");
  cmd->add_option("--which", args->which, "kind scored: sharp or border takes only the curves of that kind, on both sides (points: GT only)")
      ->check(CLI::IsMember({"sharp", "border", "all"}))
      ->capture_default_str();
  cmd->callback([args] {
    EvalOptions options;
    options.tolerance = args->tolerance;
    if (args->which == "sharp") options.which = CurveKind::sharp;
    if (args->which == "border") options.which = CurveKind::border;
    const EvalResult r = evaluate_files(args->predicted, args->gt, options);
    if (args->json)
      print_json(*args, r);
    else
      print_table(*args, r);
  });
}

}  // namespace sharplines::app
