#include "sharplines/noise.hpp"

#include "sharplines/denoise.hpp"
#include "sharplines/measure.hpp"
#include "sharplines/segmentation.hpp"

#include "pipeline/thread_count.hpp"

#include <algorithm>
#include <chrono>

namespace sharplines {

namespace {

// Fills report.timings.noise with the time from construction to destruction.
struct NoiseTimer {
  Report& report;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  ~NoiseTimer() { report.timings.noise = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

}  // namespace

void adapt_step1_to_noise(const WorkingPoints& points, Step1Result& step1, const CloudMeasure& m,
                          const Params& params, Report& report) {
  const NoiseTimer timer{report};
  const detail::ThreadCount thread_count(params.threads);
  Report::Measure& out = report.measure;
  out = {};
  out.edge_spacing = m.spacing;
  out.noise = m.noise;
  out.noise_ratio = m.spacing > 0 ? m.noise / m.spacing : 0.0;
  out.nn_spacing = m.nn_spacing;
  out.s = m.s;
  out.noise_s = m.s > 0 ? m.noise / m.s : 0.0;
  out.alpha_deg = params.alpha_max_deg;
  out.neighbour_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  if (params.noise_threshold < 0 || !(out.noise_ratio > params.noise_threshold)) return;

  // The wider fit first: its remaining noise sets the bilateral width.
  // Shifted fits (measured, mean F1 over the six parts, uniform and scanner sampling): below
  // 0.2 spacings of noise the 1-ring of candidates within 1 sigma (0.1: 0.961 against 0.950
  // unshifted, 0.933 with the 2-ring); above, the 2-ring within 0.5 sigma (0.6: 0.951
  // against 0.887 with the 1-ring; 1.0: 0.835 against 0.741 and 0.682 unshifted).
  const bool strong = out.noise_ratio >= 0.2;
  WideFitParams fit;
  fit.support_rings = params.normal_support;
  fit.shift_rings = params.normal_shift >= 0 ? params.normal_shift : (strong ? 2 : 1);
  fit.shift_distance = (strong ? 0.5 : 1.0) * m.noise;
  fit_wide_normals(points, step1.adjacency, fit, step1.normals, step1.variation);
  out.shift_rings = fit.shift_rings;
  out.fitted_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  BilateralParams bilateral;
  bilateral.iterations = params.normal_iterations;
  bilateral.range_deg = std::max(out.fitted_angle_deg, 0.1);
  bilateral_filter_normals(step1.adjacency, bilateral, step1.normals);
  out.filtered_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  out.filtered = true;
  out.alpha_deg = params.alpha_auto ? std::clamp(6.0 * out.filtered_angle_deg, std::min(5.0, params.alpha_max_deg),
                                                 params.alpha_max_deg)
                                    : params.alpha_max_deg;
  step1.clustering = grow_regions(step1.adjacency, step1.normals, step1.variation, out.alpha_deg);
  report.segmentation = segmentation_stats(step1.clustering, step1.rings);
}

}  // namespace sharplines
