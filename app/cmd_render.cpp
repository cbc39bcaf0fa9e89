// Placeholder until the render sub-command lands.
#include "commands.hpp"

#include <stdexcept>

namespace sharplines::app {

void add_render(CLI::App& app) {
  app.add_subcommand("render", "(not built yet)")->callback([] { throw std::runtime_error("render: not built yet"); });
}

}  // namespace sharplines::app
