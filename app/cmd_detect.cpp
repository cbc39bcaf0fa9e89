// Placeholder until the detect sub-command lands.
#include "commands.hpp"

#include <stdexcept>

namespace sharplines::app {

void add_detect(CLI::App& app) {
  app.add_subcommand("detect", "(not built yet)")->callback([] { throw std::runtime_error("detect: not built yet"); });
}

}  // namespace sharplines::app
