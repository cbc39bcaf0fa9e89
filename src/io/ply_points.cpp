// PLY point clouds: the reader (any encoding, any vertex layout) and the writer (binary
// little-endian, coordinates as float or double (precision.cpp), optional per-point attributes).
#include "io/io_util.hpp"
#include "io/ply_format.hpp"

#include <stdexcept>

namespace sharplines {

namespace io_detail {

RawPoints read_ply_points(std::string_view data, const std::string& file,
                          const std::string& property, const ReadOptions& options) {
  const PlyHeader h = parse_ply_header(data, file);
  const int v = h.find_element("vertex");
  if (v < 0) throw InputError(file, "PLY has no vertex element");
  const PlyElement& e = h.elements[static_cast<std::size_t>(v)];
  std::vector<int> columns = {e.find_scalar("x"), e.find_scalar("y"), e.find_scalar("z")};
  if (columns[0] < 0 || columns[1] < 0 || columns[2] < 0)
    throw InputError(file, "PLY vertex element lacks x, y or z");
  const int prop = property.empty() ? -1 : e.find_scalar(property);
  if (prop >= 0) columns.push_back(prop);
  if (e.count == 0) throw InputError(file, "no points");

  // Rows go straight into the points: no intermediate table (page faults are the cost).
  struct Sink : PlyRowSink {
    RawPoints raw;
    bool with_property = false;
    void begin(std::uint64_t rows) override {
      raw.points.resize(static_cast<std::size_t>(rows));
      if (with_property) raw.property.resize(static_cast<std::size_t>(rows));
    }
    void row(std::uint64_t i, const double* v) override {
      raw.points[static_cast<std::size_t>(i)] = Vec3(v[0], v[1], v[2]);
      if (with_property) raw.property[static_cast<std::size_t>(i)] = v[3];
    }
  } sink;
  sink.with_property = prop >= 0;
  decode_ply_element(h, data, static_cast<std::size_t>(v), columns, options.max_points, file, "vertices", sink);
  RawPoints raw = std::move(sink.raw);
  return raw;
}

}  // namespace io_detail

void write_points_ply(const std::filesystem::path& path, const PointCloud& cloud,
                      const PointAttributes& a, const WriteOptions& options) {
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* what) {
    if (size != 0 && size != n)
      throw std::invalid_argument(std::string("write_points_ply: ") + what + " has " +
                                  std::to_string(size) + " entries for " + std::to_string(n) +
                                  " points");
    return size != 0;
  };
  const bool normals = check(a.normals.size(), "normals");
  const bool cluster = check(a.cluster.size(), "cluster");
  const bool small = check(a.small.size(), "small");
  const bool border = check(a.border.size(), "border");
  const bool sharp = check(a.sharp.size(), "sharp");
  const bool rgb = check(a.rgb.size(), "rgb");

  const Precision precision = resolve_precision(options.precision, cloud.points);
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by sharplines\n";
  out += "element vertex " + std::to_string(n) + "\n";
  out += io_detail::ply_xyz_properties(precision);
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cluster) out += "property int cluster\n";
  if (small) out += "property uchar small\n";
  if (border) out += "property uchar border\n";
  if (sharp) out += "property uchar sharp\n";
  if (rgb) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";

  const std::size_t row = io_detail::xyz_bytes(precision) + (normals ? 12 : 0) + (cluster ? 4 : 0) + (small ? 1 : 0) +
                          (border ? 1 : 0) + (sharp ? 1 : 0) + (rgb ? 3 : 0);
  const std::size_t head = out.size();
  out.resize(head + n * row);
  char* p = out.data() + head;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& q = cloud.points[i];
    p = io_detail::store_xyz_le(p, q, precision);
    if (normals)
      for (int k = 0; k < 3; ++k, p += 4) io_detail::store_le<float>(p, static_cast<float>(a.normals[i][k]));
    if (cluster) {
      io_detail::store_le<std::int32_t>(p, a.cluster[i]);
      p += 4;
    }
    if (small) *p++ = static_cast<char>(a.small[i]);
    if (border) *p++ = static_cast<char>(a.border[i]);
    if (sharp) *p++ = static_cast<char>(a.sharp[i]);
    if (rgb)
      for (int k = 0; k < 3; ++k) *p++ = static_cast<char>(a.rgb[i][static_cast<std::size_t>(k)]);
  }
  io_detail::write_output(path, out, options);
}

}  // namespace sharplines
