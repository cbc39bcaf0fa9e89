// PCD points, ascii and binary, with a named property requested.
#include "fuzz_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sharplines::fuzz::fuzz_reader(data, size, [](std::string_view bytes, const sharplines::ReadOptions& o) {
    return sharplines::io_detail::read_pcd_points(bytes, "fuzz.pcd", "cluster", o);
  });
}
