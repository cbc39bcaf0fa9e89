// The viewer page (html_view.hpp): the template, script and style of viewer/ and three.js,
// embedded at build time (render/viewer_assets.hpp), with the data as base64 in a JSON block.
#include "sharplines/html_view.hpp"

#include "render/viewer_assets.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace sharplines {
namespace {

std::string base64(const void* data, std::size_t size) {
  static constexpr char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const std::uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
    out += table[v >> 18], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += table[v & 63];
  }
  if (i < size) {
    const std::uint32_t v = (b[i] << 16) | (i + 1 < size ? b[i + 1] << 8 : 0);
    out += table[v >> 18], out += table[(v >> 12) & 63];
    out += i + 1 < size ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

template <class T>
std::string base64(const std::vector<T>& v) {
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian arrays");
  return base64(v.data(), v.size() * sizeof(T));
}

// The points kept when there are more than max_shown: those whose index, scrambled by
// Knuth's multiplicative hash, falls below the kept fraction of 2^32. Deterministic, spread
// over the whole file whatever its order (a plain stride would keep every k-th scan line).
std::vector<std::uint32_t> shown_points(std::size_t n, std::size_t max_shown) {
  std::vector<std::uint32_t> kept;
  if (n <= max_shown) {
    kept.resize(n);
    for (std::size_t i = 0; i < n; ++i) kept[i] = static_cast<std::uint32_t>(i);
    return kept;
  }
  const auto limit = static_cast<std::uint64_t>(static_cast<double>(max_shown) / static_cast<double>(n) * 4294967296.0);
  for (std::size_t i = 0; i < n; ++i)
    if (static_cast<std::uint32_t>(i * 2654435761u) < limit) kept.push_back(static_cast<std::uint32_t>(i));
  return kept;
}

// Segments of curves as float32 pairs of re-centred endpoints, and each segment's curve.
void segments(const Curves& curves, const Vec3& centre, std::vector<float>& pos, std::vector<std::uint32_t>* curve_of) {
  for (std::size_t c = 0; c < curves.curves.size(); ++c) {
    const Curve& curve = curves.curves[c];
    const std::size_t m = curve.vertices.size();
    for (std::size_t i = 0; i + 1 < m + (curve.closed && m > 2 ? 1 : 0); ++i) {
      for (std::size_t end : {i, (i + 1) % m}) {
        const Vec3 p = curves.positions[curve.vertices[end]] - centre;
        for (int d = 0; d < 3; ++d) pos.push_back(static_cast<float>(p[d]));
      }
      if (curve_of) curve_of->push_back(static_cast<std::uint32_t>(c));
    }
  }
}

// "</" could end the <script> block the JSON sits in; "<\/" is the same JSON string.
std::string script_safe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

// Fills the next placeholder of the template, searching from `from` on (so that a value
// holding a placeholder's name is never filled in again); returns where the value ends.
std::size_t fill(std::string& page, std::size_t from, const std::string& key, const std::string& value) {
  const std::size_t at = page.find(key, from);
  if (at == std::string::npos) throw std::runtime_error("viewer template lacks " + key + " (viewer/view.html)");
  page.replace(at, key.size(), value);
  return at + value.size();
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

bool html_view_available(std::string* why) {
  const detail::ViewerAssets& a = detail::viewer_assets();
  if (why) *why = a.missing;
  return !a.three.empty();
}

std::string html_view(const HtmlViewInput& in) {
  const detail::ViewerAssets& assets = detail::viewer_assets();
  if (assets.three.empty())
    throw std::runtime_error("the viewer is not available: this sharplines was built without three.js (" +
                             assets.missing + "; rebuild with npm and the npm registry reachable)");
  using nlohmann::json;
  const std::size_t n = in.points.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : in.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (n == 0) lo = hi = Vec3::Zero();
  const Vec3 centre = 0.5 * (lo + hi);

  json data;
  data["title"] = in.title;
  data["three"] = assets.three_version;
  data["origin"] = {centre.x(), centre.y(), centre.z()};
  const std::vector<std::uint32_t> kept = shown_points(n, in.max_shown);
  json& pts = data["points"];
  pts["total"] = n;
  pts["shown"] = kept.size();
  pts["lo"] = {lo.x() - centre.x(), lo.y() - centre.y(), lo.z() - centre.z()};
  pts["hi"] = {hi.x() - centre.x(), hi.y() - centre.y(), hi.z() - centre.z()};
  {
    std::vector<std::uint16_t> q(3 * kept.size());
    for (std::size_t j = 0; j < kept.size(); ++j)
      for (int d = 0; d < 3; ++d) {
        const double side = hi[d] - lo[d];
        q[3 * j + d] = side > 0 ? static_cast<std::uint16_t>(std::lround((in.points[kept[j]][d] - lo[d]) / side * 65535.0)) : 0;
      }
    pts["q"] = base64(q);
  }
  if (in.cluster.size() == n && n > 0) {
    const std::int32_t top = *std::max_element(in.cluster.begin(), in.cluster.end());
    const int bytes = top < 256 ? 1 : top < 65536 ? 2 : 4;
    pts["cluster_bytes"] = bytes;
    auto pack = [&]<typename T>(T) {
      std::vector<T> c(kept.size());
      for (std::size_t j = 0; j < kept.size(); ++j) c[j] = static_cast<T>(std::max(0, in.cluster[kept[j]]));
      pts["cluster"] = base64(c);
    };
    if (bytes == 1) pack(std::uint8_t{});
    else if (bytes == 2) pack(std::uint16_t{});
    else pack(std::uint32_t{});
    if (in.small.size() == n) {
      // Per cluster, not per point: the page needs only which clusters are small.
      std::vector<std::uint8_t> small_cluster(static_cast<std::size_t>(top) + 1, 0);
      for (std::size_t i = 0; i < n; ++i)
        if (in.small[i] && in.cluster[i] >= 0) small_cluster[static_cast<std::size_t>(in.cluster[i])] = 1;
      pts["small_clusters"] = base64(small_cluster);
    }
  }
  if (in.normals.size() == n && n > 0) {
    std::vector<std::int8_t> q(3 * kept.size());
    for (std::size_t j = 0; j < kept.size(); ++j)
      for (int d = 0; d < 3; ++d)
        q[3 * j + d] = static_cast<std::int8_t>(std::lround(std::clamp(in.normals[kept[j]][d], -1.0, 1.0) * 127.0));
    pts["normals"] = base64(q);
  }
  if (in.lines) {
    std::vector<float> pos;
    std::vector<std::uint32_t> curve_of;
    segments(*in.lines, centre, pos, &curve_of);
    json& lines = data["lines"];
    lines["segments"] = base64(pos);
    lines["curve"] = base64(curve_of);
    lines["spacing"] = in.lines->spacing;
    json facts = json::array();
    for (const CurveFacts& f : curve_facts(in.points, in.cluster, in.small, *in.lines, in.spacing > 0 ? in.spacing : in.lines->spacing)) {
      json j = {{"kind", to_string(f.kind)}, {"length", f.length}, {"vertices", f.vertices}, {"closed", f.closed}};
      if (f.faces[0] >= 0) j["faces"] = json::array({f.faces[0]});
      if (f.faces[1] >= 0) j["faces"].push_back(f.faces[1]);
      if (f.faces[0] >= 0) j["face_points"] = json::array({f.face_points[0], f.face_points[1]});
      if (std::isfinite(f.bend_deg)) j["bend_deg"] = f.bend_deg;
      facts.push_back(std::move(j));
    }
    lines["curves"] = std::move(facts);
  }
  json stages = json::array();
  for (const NamedCurves& s : in.stages) {
    std::vector<float> pos;
    segments(s.curves, centre, pos, nullptr);
    stages.push_back({{"name", s.name}, {"segments", base64(pos)}});
  }
  data["stages"] = std::move(stages);

  auto module_url = [](const std::string& js) { return "data:text/javascript;base64," + base64(js.data(), js.size()); };
  const json importmap = {{"imports", {{"three", module_url(assets.three)},
                                       {"three/addons/controls/OrbitControls.js", module_url(assets.orbit_controls)}}}};
  std::string page = assets.html;
  std::size_t at = fill(page, 0, "{{TITLE}}", html_escape(in.title.empty() ? "sharplines view" : in.title));
  at = fill(page, at, "{{STYLE}}", assets.css);
  at = fill(page, at, "{{IMPORTMAP}}", importmap.dump());
  at = fill(page, at, "{{DATA}}", script_safe(data.dump()));
  // The report in its own block, as the text detect wrote (the page parses it apart, so a
  // report it cannot read leaves the rest of the page working).
  at = fill(page, at, "{{REPORT}}", script_safe(in.report_json.empty() ? "null" : in.report_json));
  fill(page, at, "{{SCRIPT}}", script_safe(assets.js));
  return page;
}

}  // namespace sharplines
