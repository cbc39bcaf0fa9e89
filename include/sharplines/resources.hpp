// Resource checks made before the pipeline allocates for a cloud, so that a cloud too large
// for the machine is refused with a clear message instead of the process being killed.
#pragma once

#include "sharplines/params.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace sharplines {

// Upper estimate of the memory run_pipeline needs for `points` points with these
// parameters, in bytes (measured peak resident size per point, rounded up; see README,
// "Limits").
std::uint64_t estimate_pipeline_bytes(std::uint64_t points, const Params& params);

// The memory the kernel says can be used without swapping (MemAvailable of /proc/meminfo),
// or nothing when that is unknown (not Linux, /proc not mounted).
std::optional<std::uint64_t> available_memory_bytes();

// Throws InputError(file, ...) when the estimate for `points` exceeds `available` (when it is
// known), naming both sizes. available defaults to available_memory_bytes().
void check_memory(const std::string& file, std::uint64_t points, const Params& params);
void check_memory(const std::string& file, std::uint64_t points, const Params& params,
                  std::optional<std::uint64_t> available);

}  // namespace sharplines
