// LAS points (1.0 to 1.4, uncompressed).
#include "fuzz_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sharplines::fuzz::fuzz_reader(data, size, [](std::string_view bytes, const sharplines::ReadOptions& o) {
    return sharplines::io_detail::read_las_points(bytes, "fuzz.las", o);
  });
}
