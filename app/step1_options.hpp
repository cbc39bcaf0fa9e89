// Options of step 1 (and of the run), shared by the commands that run it (segment, detect).
#pragma once

#include "sharplines/params.hpp"

#include <CLI/CLI.hpp>

namespace sharplines::app {

// --k, --alpha, --threads, written into `params`. Check them with params.validate().
void add_step1_options(CLI::App* cmd, Params& params);

// --k far beyond what the method needs: the Delaunay 1-ring of a point takes its ~6 (up to
// ~12) nearest neighbours in the tangent plane, which the paper's k = 20 covers, and time
// grows faster than k (measured, 15k-point cube, one thread: 0.59 s at k = 20, 1.9 s at 80,
// 4.5 s at 160, 10 s at 320, 34 s at 640; F1 = 1.0 at every k). With the k in effect,
// min(k, points - 1): above 100 a warning on stderr, above 1000 refused (InputError).
void check_k(const Params& params, std::size_t points);

}  // namespace sharplines::app
