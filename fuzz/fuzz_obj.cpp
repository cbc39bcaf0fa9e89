// OBJ points (the `v` lines).
#include "fuzz_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return sharplines::fuzz::fuzz_reader(data, size, [](std::string_view bytes, const sharplines::ReadOptions& o) {
    return sharplines::io_detail::read_obj_points(bytes, "fuzz.obj", o);
  });
}
