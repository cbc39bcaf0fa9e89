#include "sharplines/render.hpp"

#include "sharplines/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

namespace sharplines {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), rgb.begin() + i);
}

Rgb Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  std::copy(c.begin(), c.end(), rgb.begin() + i);
}

static bool parse_number(std::string_view s, double& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

View parse_view(const std::string& text) {
  if (text == "iso") return View{};
  if (text == "front") return {0, 0};
  if (text == "right") return {90, 0};
  if (text == "back") return {180, 0};
  if (text == "left") return {-90, 0};
  if (text == "top") return {0, 90};
  if (text == "bottom") return {0, -90};
  const auto comma = text.find(',');
  View v;
  if (comma == std::string::npos || !parse_number(std::string_view(text).substr(0, comma), v.azimuth) ||
      !parse_number(std::string_view(text).substr(comma + 1), v.elevation) || std::abs(v.elevation) > 90)
    throw InputError("", "--view '" + text +
                             "': expected iso, front, back, left, right, top, bottom or AZ,EL in degrees "
                             "(EL in [-90, 90])");
  return v;
}

std::array<int, 2> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const char* s = text.data();
    const auto r1 = std::from_chars(s, s + x, w);
    const auto r2 = std::from_chars(s + x + 1, s + text.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == s + x && r2.ec == std::errc() && r2.ptr == s + text.size();
  }
  if (!ok || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw InputError("", "--size '" + text + "': expected WxH, each from 16 to 8192 pixels");
  return {w, h};
}

static void view_axes(const View& view, Vec3& right, Vec3& up, Vec3& toward) {
  const double az = view.azimuth * std::numbers::pi / 180, el = view.elevation * std::numbers::pi / 180;
  toward = Vec3(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
  // From the azimuth, not from up x toward, so that the top and bottom views stay defined.
  right = Vec3(std::cos(az), std::sin(az), 0.0);
  up = toward.cross(right);
}

Camera Camera::framed(const std::vector<Vec3>& points, const RenderOptions& options) {
  Camera c;
  view_axes(options.view, c.right, c.up, c.toward);
  c.width = options.width;
  c.height = options.height;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Vec3& p : points) {
    const double x = p.dot(c.right), y = p.dot(c.up);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  if (points.empty()) x0 = x1 = y0 = y1 = 0;
  c.cx = 0.5 * (x0 + x1);
  c.cy = 0.5 * (y0 + y1);
  const double m = options.margin * std::min(options.width, options.height);
  const double w = std::max(x1 - x0, 1e-12), h = std::max(y1 - y0, 1e-12);
  c.scale = std::min((options.width - 2 * m) / w, (options.height - 2 * m) / h);
  if (x1 - x0 <= 1e-12 && y1 - y0 <= 1e-12) c.scale = 1.0;  // one point: any scale frames it
  return c;
}

Vec3 Camera::project(const Vec3& p) const {
  return {(p.dot(right) - cx) * scale + 0.5 * width, 0.5 * height - (p.dot(up) - cy) * scale, p.dot(toward)};
}

namespace {

Rgb shade(Rgb c, double s) {
  auto f = [s](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * s), 0L, 255L)); };
  return {f(c[0]), f(c[1]), f(c[2])};
}

// Splat radius that covers the projected surface without holes: about one projected point
// spacing (1.6 x: random samples leave gaps and only about half of a closed part faces the camera), taking the data's screen box as the area the points spread over.
double auto_radius(const std::vector<Vec3>& screen) {
  if (screen.empty()) return 1.0;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Vec3& s : screen) x0 = std::min(x0, s.x()), x1 = std::max(x1, s.x()), y0 = std::min(y0, s.y()), y1 = std::max(y1, s.y());
  const double area = (x1 - x0) * (y1 - y0);
  return std::clamp(1.6 * std::sqrt(area / static_cast<double>(screen.size())), 0.75, 16.0);
}

// Random samples leave gaps between splats through which the far side of the part (or the
// background) shows. A pixel is in such a gap when, in at least 3 of 4 directions (two
// opposite samples `reach` pixels away each), the surface on both sides is nearer by more
// than `tolerance`; it takes the colour and depth of the nearest of those samples.
void fill_holes(Image& image, std::vector<float>& depth, int reach, float tolerance) {
  if (reach < 2) return;
  const int W = image.width, H = image.height;
  const std::vector<float> z = depth;
  const std::vector<std::uint8_t> rgb = image.rgb;
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (int y = reach; y < H - reach; ++y)
    for (int x = reach; x < W - reach; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * W + x;
      int enclosed = 0;
      std::size_t nearest = k;
      for (const auto& d : dirs) {
        const std::size_t a = k + static_cast<std::ptrdiff_t>(d[1] * reach) * W + d[0] * reach;
        const std::size_t b = k - static_cast<std::ptrdiff_t>(d[1] * reach) * W - d[0] * reach;
        if (z[a] > z[k] + tolerance && z[b] > z[k] + tolerance) {
          ++enclosed;
          if (z[a] > z[nearest]) nearest = a;
          if (z[b] > z[nearest]) nearest = b;
        }
      }
      if (enclosed < 3) continue;
      depth[k] = z[nearest];
      std::copy_n(rgb.begin() + static_cast<std::ptrdiff_t>(nearest) * 3, 3, image.rgb.begin() + static_cast<std::ptrdiff_t>(k) * 3);
    }
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  std::vector<Vec3> all = scene.points;
  for (const Segment& s : scene.segments) all.push_back(s.a), all.push_back(s.b);
  return render(scene, options, Camera::framed(all, options));
}

Image render(const Scene& scene, const RenderOptions& o, const Camera& cam) {
  const int W = o.width, H = o.height;
  Image image(W, H, o.background);
  const float empty = -std::numeric_limits<float>::infinity();
  std::vector<float> depth(static_cast<std::size_t>(W) * H, empty);

  const std::size_t n = scene.points.size();
  std::vector<Vec3> screen(n);
  double d0 = std::numeric_limits<double>::infinity(), d1 = -d0;
  for (std::size_t i = 0; i < n; ++i) {
    screen[i] = cam.project(scene.points[i]);
    d0 = std::min(d0, screen[i].z()), d1 = std::max(d1, screen[i].z());
  }
  const double radius = o.point_radius > 0 ? o.point_radius : auto_radius(screen);
  const bool lit = scene.normals.size() == n;
  const bool coloured = scene.colours.size() == n;
  // Unoriented normals: |n . L|, the light a little above and left of the camera.
  const Vec3 light = (cam.toward + 0.45 * cam.up - 0.3 * cam.right).normalized();
  const int ir = static_cast<int>(std::ceil(radius));
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& s = screen[i];
    if (!(s.x() > -radius && s.x() < W + radius && s.y() > -radius && s.y() < H + radius)) continue;
    const double brightness = lit ? o.ambient + (1 - o.ambient) * std::abs(scene.normals[i].normalized().dot(light))
                                      : o.ambient + (1 - o.ambient) * (0.4 + 0.6 * (d1 > d0 ? (s.z() - d0) / (d1 - d0) : 1.0));
    const double b = o.shade_levels > 0 ? std::round(brightness * o.shade_levels) / o.shade_levels : brightness;
    const Rgb c = shade(coloured ? scene.colours[i] : o.point_colour, b);
    const float d = static_cast<float>(s.z());
    const int cx = static_cast<int>(std::floor(s.x())), cy = static_cast<int>(std::floor(s.y()));
    for (int y = std::max(cy - ir, 0); y <= std::min(cy + ir, H - 1); ++y)
      for (int x = std::max(cx - ir, 0); x <= std::min(cx + ir, W - 1); ++x) {
        const double dx = x + 0.5 - s.x(), dy = y + 0.5 - s.y();
        if (dx * dx + dy * dy > r2 && !(x == cx && y == cy)) continue;
        float& z = depth[static_cast<std::size_t>(y) * W + x];
        if (d > z) z = d, image.set(x, y, c);
      }
  }

  // Depth differences below this are the same surface (a few splat radii, 1% of the depth).
  const double tolerance = 3.0 * radius / cam.scale + 0.01 * (n > 0 ? d1 - d0 : 0.0);
  fill_holes(image, depth, static_cast<int>(std::lround(2 * radius)), static_cast<float>(tolerance));

  // Lines: coverage per pixel kept as the maximum over segments (so joints of a polyline
  // are not blended twice), then blended once. A line pixel is hidden when the surface in
  // front of it is nearer by more than the tolerance (lines lie on the surface).
  if (scene.segments.empty()) return image;
  std::vector<float> coverage(static_cast<std::size_t>(W) * H, 0.0f);
  std::vector<std::uint8_t> kind(static_cast<std::size_t>(W) * H, 0);
  const double hw = 0.5 * o.line_width;
  for (const Segment& seg : scene.segments) {
    const Vec3 a = cam.project(seg.a), b = cam.project(seg.b);
    if (!a.allFinite() || !b.allFinite()) continue;
    const Eigen::Vector2d a2(a.x(), a.y()), ab(b.x() - a.x(), b.y() - a.y());
    const double len2 = ab.squaredNorm();
    // Clamped in double before the cast: ends far off screen must not overflow an int.
    auto px = [](double v, int hi) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(hi))); };
    const int xa = std::max(px(std::floor(std::min(a.x(), b.x()) - hw - 1), W), 0);
    const int xb = std::min(px(std::ceil(std::max(a.x(), b.x()) + hw + 1), W), W - 1);
    const int ya = std::max(px(std::floor(std::min(a.y(), b.y()) - hw - 1), H), 0);
    const int yb = std::min(px(std::ceil(std::max(a.y(), b.y()) + hw + 1), H), H - 1);
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        const double t = len2 > 0 ? std::clamp((p - a2).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const double dist = (p - a2 - t * ab).norm();
        const double cov = std::clamp(hw + 0.5 - dist, 0.0, 1.0);
        if (cov <= 0) continue;
        const std::size_t k = static_cast<std::size_t>(y) * W + x;
        const double d = a.z() + t * (b.z() - a.z());
        if (depth[k] != empty && depth[k] > d + tolerance) continue;
        if (cov > coverage[k]) coverage[k] = static_cast<float>(cov), kind[k] = static_cast<std::uint8_t>(seg.kind);
      }
  }
  for (std::size_t k = 0; k < coverage.size(); ++k) {
    if (coverage[k] <= 0) continue;
    const Rgb& lc = kind[k] == static_cast<std::uint8_t>(CurveKind::sharp)    ? o.sharp_colour
                    : kind[k] == static_cast<std::uint8_t>(CurveKind::border) ? o.border_colour
                                                                               : o.ambiguous_colour;
    for (int ch = 0; ch < 3; ++ch) {
      std::uint8_t& v = image.rgb[k * 3 + ch];
      v = static_cast<std::uint8_t>(std::lround(v + (lc[ch] - v) * static_cast<double>(coverage[k])));
    }
  }
  return image;
}

Image tile(const std::vector<Image>& panels, int columns, Rgb background) {
  if (panels.empty()) return Image(1, 1, background);
  const int pw = panels[0].width, ph = panels[0].height;
  columns = std::max(1, std::min<int>(columns, static_cast<int>(panels.size())));
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  Image sheet(pw * columns, ph * rows, background);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int ox = static_cast<int>(i) % columns * pw, oy = static_cast<int>(i) / columns * ph;
    const Image& p = panels[i];
    for (int y = 0; y < std::min(ph, p.height); ++y)
      std::copy_n(p.rgb.begin() + static_cast<std::ptrdiff_t>(y) * p.width * 3, std::min(pw, p.width) * 3,
                  sheet.rgb.begin() + (static_cast<std::ptrdiff_t>(oy + y) * sheet.width + ox) * 3);
  }
  return sheet;
}

}  // namespace sharplines
