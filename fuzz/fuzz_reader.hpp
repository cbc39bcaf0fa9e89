// Shared body of the reader fuzz targets: bad input must end in InputError, nothing else.
#pragma once

#include "io/io_util.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sharplines::fuzz {

// A small point limit keeps a fuzzed header count from asking for gigabytes; the readers
// must refuse counts above it before allocating, which the fuzzer checks through ASan's
// allocation limit (scripts/fuzz.sh sets -rss_limit_mb and -malloc_limit_mb).
inline ReadOptions fuzz_options() {
  ReadOptions o;
  o.max_points = 1'000'000;
  return o;
}

// Runs `read` on the bytes and the result through the common finishing step.
template <class Read>
int fuzz_reader(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const ReadOptions options = fuzz_options();
  try {
    io_detail::RawPoints raw = read(bytes, options);
    PointsWithProperty out = io_detail::finish_points(std::move(raw), "fuzz", options, nullptr);
    // Every point handed on is finite, and the property (if any) is aligned with them.
    for (const Vec3& p : out.cloud.points)
      if (!p.allFinite()) __builtin_trap();
    if (!out.property.empty() && out.property.size() != out.cloud.size()) __builtin_trap();
  } catch (const InputError&) {
    // A clean refusal is the expected outcome for most inputs.
  }
  return 0;
}

}  // namespace sharplines::fuzz
