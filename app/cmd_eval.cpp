// Placeholder until the eval sub-command lands.
#include "commands.hpp"

#include <stdexcept>

namespace sharplines::app {

void add_eval(CLI::App& app) {
  app.add_subcommand("eval", "(not built yet)")->callback([] { throw std::runtime_error("eval: not built yet"); });
}

}  // namespace sharplines::app
