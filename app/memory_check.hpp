// The memory check of `detect` and `segment` (resources.hpp) as the tool runs it, and its
// `--force`.
#pragma once

#include "sharplines/params.hpp"
#include "sharplines/resources.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace sharplines::app {

// Adds --force to a command.
void add_force_option(CLI::App* cmd, bool& force);

// Before the pipeline, with the cloud of `file` read (the file's size is taken from it):
// throws InputError (exit 2) when the run's estimated peak does not fit in the memory the
// kernel has available. With force, warns on
// stderr instead and runs, its address space capped (RLIMIT_AS) at what it has now plus that
// available memory: running out then ends as bad_alloc, that is exit 1, "internal error: out
// of memory" and no output, instead of the kernel's out-of-memory killer ending this or
// another process. SHARPLINES_MEM_AVAILABLE=BYTES stands in for MemAvailable and what the process holds (for tests).
void check_memory_or_force(const std::string& file, std::uint64_t points, const Params& params,
                           const RunShape& shape, bool force);

}  // namespace sharplines::app
