// detect_lines CLOUD: the closed feature lines of a point cloud, one line of text per curve.
#include <sharplines/detect.hpp>
#include <sharplines/error.hpp>
#include <sharplines/io.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: detect_lines CLOUD\n");
    return 2;
  }
  try {
    const sharplines::PointCloud cloud = sharplines::read_points(argv[1]);
    sharplines::Params params;  // the paper's defaults; e.g. params.prune.d_max = 6
    const sharplines::Detection d = sharplines::detect(cloud, params);
    std::printf("%zu points, %zu curves, %zu cycles\n", cloud.size(), d.curves.curves.size(), d.report.lines.cycles);
    for (const sharplines::Curve& c : d.curves.curves) {
      const sharplines::Vec3& first = d.curves.positions[c.vertices.front()];
      std::printf("%s curve of %zu vertices%s, from (%.4g, %.4g, %.4g)\n", sharplines::to_string(c.kind),
                  c.vertices.size(), c.closed ? ", closed" : "", first.x(), first.y(), first.z());
    }
  } catch (const sharplines::InputError& e) {  // a bad file or parameter: the message says which
    std::fprintf(stderr, "detect_lines: %s\n", e.what());
    return 2;
  }
  return 0;
}
