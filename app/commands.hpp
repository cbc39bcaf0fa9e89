// The sub-commands of the `sharplines` tool, one file each (app/cmd_<name>.cpp). Each adds
// itself to the CLI11 app with a callback that does the work; errors are thrown
// (InputError: exit 2, anything else: exit 1) and turned into one line by main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

namespace sharplines::app {

void add_generate(CLI::App& app);
void add_sample(CLI::App& app);
void add_eval(CLI::App& app);
void add_segment(CLI::App& app);
void add_detect(CLI::App& app);
void add_render(CLI::App& app);
void add_view(CLI::App& app);
void add_fit(CLI::App& app);

// Text quoted in a message, with control characters and invalid UTF-8 as \xNN (main.cpp).
std::string printable(std::string_view s);

}  // namespace sharplines::app
