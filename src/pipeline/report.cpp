#include "sharplines/report.hpp"

#include "pipeline/params_json.hpp"

#include <nlohmann/json.hpp>

namespace sharplines {

std::string Report::to_json(int indent) const {
  using nlohmann::ordered_json;
  ordered_json j;
  j["input"] = {{"file", input_file}, {"points", input_points}, {"dropped_non_finite", dropped_non_finite},
                {"duplicates", duplicates}, {"outliers", outliers}};
  // Every parameter (param_table.hpp), nested by stage: what --config reads back.
  j["parameters"] = detail::params_to_json(params);
  ordered_json automatic = ordered_json::array();
  if (n_auto) automatic.push_back("close.n");
  if (d_auto) automatic.push_back("close.d");
  j["automatic"] = std::move(automatic);  // parameters given as 0 and chosen by their rule
  j["segmentation"] = {{"clusters_small", segmentation.clusters_small},
                       {"clusters_large", segmentation.clusters_large},
                       {"small_avg_size", segmentation.small_avg_size},
                       {"ring_avg_size", segmentation.ring_avg_size}};
  j["measure"] = {{"edge_spacing", measure.edge_spacing},
                  {"noise", measure.noise},
                  {"noise_ratio", measure.noise_ratio},
                  {"nn_spacing", measure.nn_spacing},
                  {"s", measure.s},
                  {"noise_s", measure.noise_s},
                  {"wall_share", measure.wall_share},
                  {"neighbour_angle_deg", measure.neighbour_angle_deg},
                  {"filtered", measure.filtered},
                  {"support_rings", measure.support_rings},
                  {"shift_rings", measure.shift_rings},
                  {"filter_passes", measure.filter_passes},
                  {"fitted_angle_deg", measure.fitted_angle_deg},
                  {"filtered_angle_deg", measure.filtered_angle_deg},
                  {"alpha_deg", measure.alpha_deg}};
  ordered_json stage_list = ordered_json::array();
  for (const StageStats& s : stages)
    stage_list.push_back({{"name", s.name}, {"vertices", s.vertices}, {"edges", s.edges}, {"seconds", s.seconds}});
  j["stages"] = std::move(stage_list);
  j["timings"] = {{"read", timings.read},
                  {"order", timings.order},
                  {"neighbours", timings.neighbours},
                  {"rings", timings.rings},
                  {"normals", timings.normals},
                  {"region_growing", timings.region_growing},
                  {"outliers", timings.outliers},
                  {"noise", timings.noise},
                  {"border", timings.border},
                  {"graph", timings.graph},
                  {"write", timings.write},
                  {"total", timings.total}};
  j["localise"] = {{"added", localise.added},
                   {"moved", localise.moved},
                   {"junctions", localise.junctions},
                   {"quadrics", localise.quadrics},
                   {"unfitted", localise.unfitted},
                   {"pulled", localise.pulled},
                   {"rerouted", localise.rerouted},
                   {"unrouted", localise.unrouted},
                   {"seconds", localise.seconds},
                   {"fit_seconds", localise.fit_seconds},
                   {"on_data_seconds", localise.on_data_seconds},
                   {"geometry_seconds", localise.geometry_seconds}};
  j["lines"] = {{"curves", lines.curves},
                {"closed_loops", lines.closed_loops},
                {"endpoints", lines.endpoints},
                {"junctions", lines.junctions},
                {"cycles", lines.cycles},
                {"border_curves", lines.border_curves},
                {"length", lines.length},
                {"kept_open_pieces", lines.kept_open_pieces},
                {"dropped_not_sharp", lines.dropped_not_sharp},
                {"dropped_not_sharp_length", lines.dropped_not_sharp_length},
                {"dropped_unmet", lines.dropped_unmet},
                {"dropped_unmet_length", lines.dropped_unmet_length},
                {"knife_edge_vertices", lines.knife_edge_vertices},
                {"kind_cuts", lines.kind_cuts},
                {"endpoint_positions", lines.endpoint_positions}};
  ordered_json curve_list = ordered_json::array();
  for (const CurveEntry& c : curves) {
    const CurveGeometry& g = c.geometry;
    curve_list.push_back({{"kind", to_string(c.kind)},
                          {"closed", c.closed},
                          {"vertices", c.vertices},
                          {"length", c.length},
                          {"faces", {g.face_a, g.face_b}},
                          {"dihedral_deg", g.dihedral_deg},  // NaN: null
                          {"convexity", to_string(g.convexity)},
                          {"side_normals", c.side_normals}});
  }
  j["curves"] = std::move(curve_list);
  return j.dump(indent);
}

}  // namespace sharplines
