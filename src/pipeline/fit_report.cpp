// The fitted network as JSON (fit.hpp, fit_report_json): the --fit-report file and the "fit"
// object of detect's report.
#include "sharplines/fit.hpp"

#include <nlohmann/json.hpp>

namespace sharplines {

namespace {

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string fit_report_json(const FitResult& r, int indent, double spacing) {
  nlohmann::json j;
  j["tolerance"] = r.tolerance;
  j["seconds"] = r.seconds;
  j["curves"] = r.curves.size();
  j["points"] = r.points.size();
  j["junctions"] = r.junctions;
  j["primitives"] = r.primitive_count();
  for (PrimitiveKind k : {PrimitiveKind::line, PrimitiveKind::arc, PrimitiveKind::circle, PrimitiveKind::spline})
    j["counts"][to_string(k)] = r.primitive_count(k);
  double max_dev = 0.0;
  nlohmann::json curves = nlohmann::json::array();
  for (const FittedCurve& c : r.curves) {
    max_dev = std::max(max_dev, c.max_deviation);
    nlohmann::json jc;
    jc["kind"] = to_string(c.kind);
    jc["closed"] = c.closed;
    jc["source_curve"] = c.source;
    jc["vertices"] = c.vertices;
    jc["max_deviation"] = c.max_deviation;
    jc["rms_deviation"] = c.rms_deviation;
    jc["types"] = nlohmann::json::array();
    jc["primitives"] = nlohmann::json::array();
    for (const Primitive& p : c.primitives) {
      jc["types"].push_back(to_string(p.kind));
      nlohmann::json jp;
      jp["type"] = to_string(p.kind);
      jp["start"] = vec(r.points[p.start]);
      jp["end"] = vec(r.points[p.end]);
      jp["start_point"] = p.start;
      jp["end_point"] = p.end;
      jp["max_deviation"] = p.max_deviation;
      jp["rms_deviation"] = p.rms_deviation;
      if (p.kind == PrimitiveKind::line) {
        jp["length"] = (r.points[p.end] - r.points[p.start]).norm();
      } else if (p.kind == PrimitiveKind::spline) {
        jp["degree"] = p.degree;
        jp["controls"] = nlohmann::json::array();
        for (const Vec3& q : p.controls) jp["controls"].push_back(vec(q));
        jp["knots"] = p.knots;
      } else {
        jp["centre"] = vec(p.centre);
        jp["normal"] = vec(p.normal);
        jp["radius"] = p.radius;
        jp["sweep_deg"] = p.sweep * 180.0 / 3.14159265358979323846;
      }
      jc["primitives"].push_back(std::move(jp));
    }
    curves.push_back(std::move(jc));
  }
  j["max_deviation"] = max_dev;
  if (spacing > 0) {
    j["spacing"] = spacing;
    j["tolerance_s"] = r.tolerance / spacing;
    j["max_deviation_s"] = max_dev / spacing;
  }
  j["curve_list"] = std::move(curves);
  return j.dump(indent);
}

}  // namespace sharplines
