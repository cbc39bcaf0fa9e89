// Precision::automatic's rule (io.hpp): float unless rounding to float moves a coordinate by
// more than 1e-6 of the extent. A millionth of the part is far below any spacing a scan
// has (a 100M-point part is ~1e4 spacings across: 1e-2 spacing), and float holds it for any
// cloud centred within ~8 extents of the origin; clouds far from it (georeferenced scans,
// an offset of 1e7) get double.
#include "io/io_util.hpp"

#include <cmath>

namespace sharplines {

bool float_is_enough(const std::vector<Vec3>& points) {
  if (points.empty()) return true;
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double allowed = 1e-6 * (hi - lo).norm();
  for (const Vec3& p : points)
    for (int k = 0; k < 3; ++k) {
      const double rounded = static_cast<double>(static_cast<float>(p[k]));
      // Not `> allowed`: a NaN or a coordinate beyond float's range fails this test too.
      if (!(std::abs(rounded - p[k]) <= allowed)) return false;
    }
  return true;
}

Precision resolve_precision(Precision precision, const std::vector<Vec3>& points) {
  if (precision != Precision::automatic) return precision;
  return float_is_enough(points) ? Precision::float32 : Precision::float64;
}

namespace io_detail {

std::string ply_xyz_properties(Precision p) {
  return p == Precision::float32 ? "property float x\nproperty float y\nproperty float z\n"
                                 : "property double x\nproperty double y\nproperty double z\n";
}

char* store_xyz_le(char* out, const Vec3& q, Precision p) {
  for (int k = 0; k < 3; ++k) {
    if (p == Precision::float32) {
      store_le<float>(out, static_cast<float>(q[k]));
      out += 4;
    } else {
      store_le<double>(out, q[k]);
      out += 8;
    }
  }
  return out;
}

void write_output(const std::filesystem::path& path, std::string_view content, const WriteOptions& options) {
  if (options.staged)
    options.staged->write(path, content);
  else
    write_file_atomically(path, content);
}

}  // namespace io_detail

}  // namespace sharplines
