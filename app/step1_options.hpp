// Options of step 1 (and of the run), shared by the commands that run it (segment, detect).
#pragma once

#include "sharplines/params.hpp"

#include <CLI/CLI.hpp>

namespace sharplines::app {

// --k, --alpha, --threads, written into `params`. Check them with params.validate().
void add_step1_options(CLI::App* cmd, Params& params);

}  // namespace sharplines::app
