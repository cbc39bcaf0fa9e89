// Triangle meshes (OFF, STL ascii / binary, OBJ, PLY faces) through read_mesh's decoder,
// then repair, the ground-truth curves and a small sample. The first byte picks the format;
// the rest is the file. OFF and STL also go through read_mesh_points (point input).
#include "io/io_util.hpp"
#include "sharplines/mesh_sample.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExt[] = {".off", ".stl", ".obj", ".ply"};
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    // OFF and STL as point input (read_points): the vertices, STL corners deduplicated.
    const std::string_view ext = kExt[data[0] & 3];
    if (ext == ".off" || ext == ".stl") {
      const auto raw = sharplines::io_detail::read_mesh_points(bytes, "fuzz", ext, {});
      for (std::size_t i = 1; i < raw.points.size() && ext == ".stl"; ++i)
        if (raw.points[i] == raw.points[i - 1]) __builtin_trap();  // a repeat left behind
    }
  } catch (const sharplines::InputError&) {
  }
  try {
    const sharplines::TriangleMesh mesh = sharplines::io_detail::read_mesh_bytes(bytes, "fuzz", kExt[data[0] & 3]);
    for (const auto& t : mesh.triangles)
      for (std::uint32_t v : t)
        if (v >= mesh.positions.size()) __builtin_trap();
    for (const sharplines::Vec3& p : mesh.positions)
      if (!p.allFinite()) __builtin_trap();
    sharplines::MeshSampleOptions o;
    o.points = 20;
    o.noise = 0.1;
    const sharplines::MeshSample s = sharplines::sample_mesh(mesh, o);
    if (s.cloud.size() != o.points) __builtin_trap();
    for (const sharplines::Curve& c : s.ground_truth.curves)
      for (std::uint32_t v : c.vertices)
        if (v >= s.ground_truth.positions.size()) __builtin_trap();
  } catch (const sharplines::InputError&) {
  }
  return 0;
}
