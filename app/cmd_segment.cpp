// Placeholder until the segment sub-command lands.
#include "commands.hpp"

#include <stdexcept>

namespace sharplines::app {

void add_segment(CLI::App& app) {
  app.add_subcommand("segment", "(not built yet)")->callback([] { throw std::runtime_error("segment: not built yet"); });
}

}  // namespace sharplines::app
