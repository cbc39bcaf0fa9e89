// The whole method on tiny clouds: the fuzzed bytes become 5-300 points on a coarse integer
// lattice (so duplicates, collinear and coplanar sets, and far outliers are common), plus a
// few parameters. The pipeline must finish, or refuse with InputError; the lines it returns
// must index their own vertices and have finite positions.
#include "sharplines/error.hpp"
#include "sharplines/pipeline.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sharplines;
  constexpr std::size_t header = 4, per_point = 3;
  if (size < header + 5 * per_point) return 0;
  Params params;
  params.step1.k = 3 + data[0] % 30;                          // 3..32, often above the point count
  params.step1.alpha_max_deg = 1.0 + data[1] % 60;            // 1..60 degrees
  params.prune.d_max = 1 + data[2] % 8;
  params.smooth.method = static_cast<SmoothMethod>(data[3] % 3);
  params.border.enabled = (data[3] >> 2) & 1;
  params.threads = 1;
  const double scale = (data[3] >> 3) & 1 ? 1e-3 : 1.0;  // also try a small, offset cloud
  const Vec3 offset = (data[3] >> 4) & 1 ? Vec3(1e6, -2e6, 3e5) : Vec3::Zero();

  PointCloud cloud;
  const std::size_t n = std::min<std::size_t>(300, (size - header) / per_point);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* b = data + header + i * per_point;
    // Signed lattice coordinates in [-128, 127].
    const Vec3 q(static_cast<std::int8_t>(b[0]), static_cast<std::int8_t>(b[1]), static_cast<std::int8_t>(b[2]));
    cloud.points.push_back(offset + scale * q);
  }
  try {
    Report report;
    const PipelineResult result = run_pipeline(cloud, params, report);
    for (const Vec3& p : result.curves.positions)
      if (!p.allFinite()) __builtin_trap();
    for (const Curve& c : result.curves.curves)
      for (std::uint32_t v : c.vertices)
        if (v >= result.curves.positions.size()) __builtin_trap();
  } catch (const InputError&) {
  }
  return 0;
}
