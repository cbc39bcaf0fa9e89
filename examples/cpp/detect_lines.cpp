// detect_lines CLOUD: the closed feature lines of a point cloud, one line of text per curve.
#include <sharplines/error.hpp>
#include <sharplines/io.hpp>
#include <sharplines/pipeline.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: detect_lines CLOUD\n");
    return 2;
  }
  try {
    const sharplines::PointCloud cloud = sharplines::read_points(argv[1]);
    sharplines::Params params;  // the paper's defaults; params.prune.d_max = 5, ...
    sharplines::Report report;
    const sharplines::PipelineResult result = sharplines::run_pipeline(cloud, params, report);
    std::printf("%zu points, %zu curves, %zu cycles\n", cloud.size(), result.curves.curves.size(),
                report.lines.cycles);
    for (const sharplines::Curve& c : result.curves.curves)
      std::printf("%s curve of %zu vertices%s\n", sharplines::to_string(c.kind), c.vertices.size(),
                  c.closed ? ", closed" : "");
  } catch (const sharplines::InputError& e) {
    std::fprintf(stderr, "detect_lines: %s\n", e.what());
    return 2;
  }
  return 0;
}
