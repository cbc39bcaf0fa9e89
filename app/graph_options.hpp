// Options of steps 2-7 (d_max, n, d, smoothing) and of the border, shared by the commands that run them.
#pragma once

#include "sharplines/params.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sharplines::app {

// `smooth` receives the --smooth word; turn it into Params with parse_smooth_method.
void add_graph_options(CLI::App* cmd, Params& params, std::string& smooth);
// "none", "taubin", "snap"; anything else is an InputError.
SmoothMethod parse_smooth_method(const std::string& word);

}  // namespace sharplines::app
