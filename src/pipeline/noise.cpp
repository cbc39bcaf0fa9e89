#include "sharplines/noise.hpp"

#include "sharplines/denoise.hpp"
#include "sharplines/measure.hpp"
#include "sharplines/segmentation.hpp"

#include "pipeline/thread_count.hpp"

#include <algorithm>

namespace sharplines {

NoiseAdapted adapt_step1_to_noise(const WorkingPoints& points, Step1Result step1, const CloudMeasure& m,
                                  const Params& params) {
  const detail::ThreadCount thread_count(params.threads);
  const NoiseParams& noise = params.noise;
  const double alpha_max = params.step1.alpha_max_deg;
  Report::Measure out;
  out.edge_spacing = m.spacing;
  out.noise = m.noise;
  out.noise_ratio = m.spacing > 0 ? m.noise / m.spacing : 0.0;
  out.nn_spacing = m.nn_spacing;
  out.s = m.s;
  out.noise_s = m.s > 0 ? m.noise / m.s : 0.0;
  out.wall_share = m.wall_share;
  out.alpha_deg = alpha_max;
  out.neighbour_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  if (noise.threshold < 0 || !(out.noise_ratio > noise.threshold)) return {std::move(step1), out};

  // The wider fit first: its remaining noise sets the bilateral width.
  // Shifted fits (measured, mean F1 over the six parts, uniform and scanner sampling): below
  // 0.2 spacings of noise the 1-ring of candidates within 1 sigma (0.1: 0.961 against 0.950
  // unshifted, 0.933 with the 2-ring); above, the 2-ring within 0.5 sigma (0.6: 0.951
  // against 0.887 with the 1-ring; 1.0: 0.835 against 0.741 and 0.682 unshifted).
  const bool strong = out.noise_ratio >= 0.2;
  // The recipe's strength follows the noise: below light_below (0.16 edge spacings, about
  // 0.35 s) the 2-ring fit and 5 passes, whose narrower support keeps fine detail the 3-ring
  // and 20 passes blur, above them the full recipe, which the weak one cannot hold at 0.4 s
  // and beyond (docs/REAL_PARTS.md, "Noise path strength": corpus mean F1 at 0.15 / 0.2 /
  // 0.3 s 0.702 / 0.706 / 0.703 -> 0.747 / 0.732 / 0.716, generated shapes 0.980 / 0.992 /
  // 0.990 -> 0.994 / 0.998 / 0.996; at 0.4 s shapes 0.989 -> 0.975, at 1.0 s 0.967 -> 0.794).
  const bool light = out.noise_ratio < noise.light_below;
  out.support_rings = noise.support_rings > 0 ? noise.support_rings : light ? 2 : 3;
  out.filter_passes = noise.iterations >= 0 ? noise.iterations : light ? 5 : 20;
  WideFit fit{.support_rings = out.support_rings,
              .shift_rings = noise.shift_rings >= 0 ? noise.shift_rings : (strong ? 2 : 1),
              .shift_distance = (strong ? 0.5 : 1.0) * m.noise};
  fit_wide_normals(points, step1.adjacency, fit, step1.normals, step1.variation);
  out.shift_rings = fit.shift_rings;
  out.fitted_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  // Where the light fit leaves the normals scattered, its support is too small for the
  // surface (the thin-walled parts: a median 8.6-18 degrees between neighbours at 0.15-0.3 s,
  // every other part of the corpus 0.9-4.1 and the generated shapes about 2 at 0.34 s): the
  // full recipe instead (t13_data at 0.15 / 0.2 / 0.3 s 0.426 / 0.331 / 0.270 -> 0.481 /
  // 0.470 / 0.469 as before the light one; TR12J_OCC 0.294 / 0.234 / 0.222 -> 0.221 / 0.217
  // / 0.235).
  constexpr double scattered_deg = 6.0;
  if (light && noise.support_rings <= 0 && out.fitted_angle_deg > scattered_deg) {
    out.support_rings = fit.support_rings = 3;
    if (noise.iterations < 0) out.filter_passes = 20;
    fit_wide_normals(points, step1.adjacency, fit, step1.normals, step1.variation);
    out.fitted_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  }
  bilateral_filter_normals(step1.adjacency, out.filter_passes, std::max(out.fitted_angle_deg, 0.1), step1.normals);
  out.filtered_angle_deg = median_neighbour_angle_deg(step1.normals, step1.adjacency);
  out.filtered = true;
  out.alpha_deg = noise.alpha_auto ? std::clamp(6.0 * out.filtered_angle_deg, std::min(5.0, alpha_max), alpha_max)
                                   : alpha_max;
  step1.clustering = grow_regions(step1.adjacency, step1.normals, step1.variation, out.alpha_deg);
  return {std::move(step1), out};
}

}  // namespace sharplines
