#include "labels.hpp"

#include <cmath>

namespace sharplines::app {

static std::array<std::uint8_t, 3> bright_colour(std::size_t index) {
  const double hue = std::fmod(0.13 + 0.618033988749895 * static_cast<double>(index), 1.0) * 6.0;
  const double s = 0.85, v = 0.95;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    case 5: r = v; g = p; b = q; break;
    default: break;
  }
  auto byte = [](double x) { return static_cast<std::uint8_t>(std::lround(255.0 * x)); };
  return {byte(r), byte(g), byte(b)};
}

PointAttributes segmentation_attributes(const PointLabels& labels) {
  const Clustering& c = labels.clustering;
  const std::size_t n = c.label.size();
  double mean = 0;
  for (std::uint32_t s : c.size) mean += s;
  mean = c.count() > 0 ? mean / static_cast<double>(c.count()) : 0.0;

  std::vector<std::array<std::uint8_t, 3>> cluster_colour(c.count(), {60, 60, 60});
  std::vector<std::uint8_t> cluster_small(c.count(), 1);
  std::size_t large_index = 0;
  for (std::size_t i = 0; i < c.count(); ++i)
    if (c.size[i] >= mean) {
      cluster_small[i] = 0;
      cluster_colour[i] = bright_colour(large_index++);
    }

  PointAttributes a;
  a.cluster.assign(c.label.begin(), c.label.end());
  a.small.resize(n);
  a.rgb.resize(n);
  a.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    a.small[i] = cluster_small[c.label[i]];
    a.rgb[i] = cluster_colour[c.label[i]];
    a.normals[i] = labels.normals[i].cast<double>();
  }
  if (labels.border.size() == n) a.border = labels.border;
  return a;
}

}  // namespace sharplines::app
