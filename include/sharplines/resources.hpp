// Resource checks made before the pipeline allocates for a cloud, so that a cloud too large
// for the machine is refused with a clear message instead of the process being killed.
#pragma once

#include "sharplines/params.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace sharplines {

// What a run does besides the pipeline's own arrays, as far as memory goes.
struct RunShape {
  bool segment_only = false;     // `segment`: step 1 only, then the labelled points written
  bool labels = false;           // `detect --labels`: the labelled points written after the run
  bool render = false;           // `detect --render`: the six-panel sheet drawn after the run
  std::uint64_t file_bytes = 0;  // the point file's size (read whole, mapped, while parsed)
};

// Which normals step 1 ends with (noise.hpp); it is known only once the noise is measured,
// inside the pipeline, so a check made before it takes `unknown`: the larger of the two.
enum class NoisePath { clean, noisy, unknown };

// The estimated peak resident size of a whole run over `points` points, and the stage it
// peaks in: the largest of its stages' costs, each a fixed part plus bytes a point fitted to
// measured peaks (resources.cpp has each and its measurements; README, "Limits").
struct MemoryEstimate {
  std::uint64_t bytes = 0;
  const char* stage = "";  // "reading", "step 1", "noise filtering", "writing the labelled points", "--render"
};
MemoryEstimate estimate_run_memory(std::uint64_t points, const Params& params, const RunShape& shape,
                                   NoisePath path = NoisePath::unknown);

// The peak of `detect` without --labels or --render (estimate_run_memory's bytes).
std::uint64_t estimate_pipeline_bytes(std::uint64_t points, const Params& params);

// The memory the kernel says can be used without swapping (MemAvailable of /proc/meminfo),
// or nothing when that is unknown (not Linux, /proc not mounted).
std::optional<std::uint64_t> available_memory_bytes();

// The process's resident size now (VmRSS of /proc/self/status), or nothing when unknown.
std::optional<std::uint64_t> resident_bytes();
// The process's address space now (VmSize), or nothing when unknown.
std::optional<std::uint64_t> address_space_bytes();

// What a check made now may count on: MemAvailable and what the process holds already; or,
// when the environment variable SHARPLINES_MEM_AVAILABLE=BYTES is set (for tests), that as
// all the run can have and nothing held, so that what the process holds (the runtime's own,
// several times larger under AddressSanitizer, or Python's) does not change a test's answer.
// Throws InputError("SHARPLINES_MEM_AVAILABLE", ...) when that is not a number of bytes.
struct MemoryRoom {
  std::optional<std::uint64_t> available;
  std::uint64_t held = 0;
};
MemoryRoom memory_room();

// Throws InputError(file, ...) when the estimate for `points` exceeds `available` (when it is
// known) plus `held`, what the process already holds (the cloud it has read: counted in the
// estimate, and no longer in MemAvailable). The message names both sizes, the stage of the
// peak, by how much it is short, and what would fit: the largest cloud (subsampling), and
// the run without --labels / --render / the noise filtering when those make it fit.
// available defaults to available_memory_bytes(), held to resident_bytes().
void check_memory(const std::string& file, std::uint64_t points, const Params& params, const RunShape& shape);
void check_memory(const std::string& file, std::uint64_t points, const Params& params, const RunShape& shape,
                  std::optional<std::uint64_t> available, std::uint64_t held);

}  // namespace sharplines
