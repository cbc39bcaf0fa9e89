// sharplines: closed sharp feature lines from point clouds.
// Exit codes: 0 done, 2 bad input or usage, 1 internal failure.
#include "commands.hpp"

#include "sharplines/error.hpp"

#include <cstdio>
#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"sharplines: closed sharp feature lines from point clouds (Demarsin et al. 2007)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sharplines 0.1.0");
  sharplines::app::add_generate(app);
  sharplines::app::add_eval(app);
  sharplines::app::add_segment(app);
  sharplines::app::add_detect(app);
  sharplines::app::add_render(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sharplines: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const sharplines::InputError& e) {
    std::cerr << "sharplines: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sharplines: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
