// Progress of a long run, for a user watching a terminal (the command line draws it; the
// library only reports). Called at the start and the end of each stage, and now and then
// within the long per-point ones; never from two threads at once.
#pragma once

#include <cstddef>
#include <functional>
#include <string_view>

namespace sharplines {

// stage: a short name ("order", "step 1", "region growing", "outliers", "noise", "border",
// "graph"); done of total: points processed so far in it (graph: stages done, total 0).
using Progress = std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

}  // namespace sharplines
