// sharplines: closed sharp feature lines from point clouds.
// Exit codes: 0 done, 2 bad input or usage, 1 internal failure, 130 interrupted (README).
#include "commands.hpp"
#include "huge_pages.hpp"

#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include <unistd.h>

namespace {

// Ctrl-C (or SIGTERM) in the middle of a run: every writer writes `<target>.tmp-<pid>` and
// renames it when complete (atomic_file.hpp), so the only partial files are those temporary
// ones, whatever the output (lines, report, labels, --stages, --render). The handler removes
// those in flight (unlink is async-signal-safe) and exits with 130, leaving earlier outputs
// as they were.
extern "C" void on_interrupt(int) {
  sharplines::remove_in_flight_temp_files();
  ::_exit(130);
}

void exit_cleanly_on_interrupt() {
  for (int sig : {SIGINT, SIGTERM}) {
    // A signal ignored by whoever started us (nohup, a background job) stays ignored.
    if (std::signal(sig, on_interrupt) == SIG_IGN) std::signal(sig, SIG_IGN);
  }
}

}  // namespace

int main(int argc, char** argv) {
  sharplines::app::restart_with_huge_pages(argv);
  CLI::App app{"sharplines: closed sharp feature lines from point clouds (Demarsin et al. 2007)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sharplines 0.1.0");
  sharplines::app::add_generate(app);
  sharplines::app::add_sample(app);
  sharplines::app::add_eval(app);
  sharplines::app::add_segment(app);
  sharplines::app::add_detect(app);
  sharplines::app::add_render(app);
  exit_cleanly_on_interrupt();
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
  } catch (const std::bad_alloc&) {
    std::cerr << "sharplines: internal error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sharplines: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
