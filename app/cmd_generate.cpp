// Placeholder until the generate sub-command lands.
#include "commands.hpp"

#include <stdexcept>

namespace sharplines::app {

void add_generate(CLI::App& app) {
  app.add_subcommand("generate", "(not built yet)")->callback([] { throw std::runtime_error("generate: not built yet"); });
}

}  // namespace sharplines::app
