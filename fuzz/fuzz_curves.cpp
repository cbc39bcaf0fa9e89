// Line files (OBJ `l` lines and their geometry comments, PLY edge elements and their
// geometry properties) through read_curves. The first byte picks
// the format; the rest is the file, written to a private temporary file because
// read_curves takes a path.
#include "sharplines/error.hpp"
#include "sharplines/io.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool ply = data[0] & 1;
  const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
  const std::filesystem::path path =
      dir / ("sharplines-fuzz-" + std::to_string(::getpid()) + (ply ? ".ply" : ".obj"));
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const sharplines::Curves curves = sharplines::read_curves(path);
    // Every index a curve uses names a vertex.
    for (const sharplines::Curve& c : curves.curves)
      for (std::uint32_t v : c.vertices)
        if (v >= curves.positions.size()) __builtin_trap();
    // The geometry, when read, is one per curve, and the side normals one per position.
    if (!curves.geometry.empty() && curves.geometry.size() != curves.curves.size()) __builtin_trap();
    if (curves.side_normal_a.size() != curves.side_normal_b.size()) __builtin_trap();
    if (!curves.side_normal_a.empty() && curves.side_normal_a.size() != curves.positions.size()) __builtin_trap();
  } catch (const sharplines::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
