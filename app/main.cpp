// sharplines: closed sharp feature lines from point clouds.
// Exit codes: 0 done, 2 bad input or usage, 1 internal failure, 130 interrupted (README).
#include "commands.hpp"

#include "sharplines/error.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

// Ctrl-C (or SIGTERM) in the middle of a run: every writer writes `<target>.tmp-<pid>` and
// renames it when complete, so the only partial files are those temporary ones. Their names
// are known from the command line before anything runs; the handler removes them (unlink is
// async-signal-safe) and exits with 130, leaving earlier outputs as they were.
std::vector<std::string> temp_files;

extern "C" void on_interrupt(int) {
  for (const std::string& t : temp_files) ::unlink(t.c_str());
  ::_exit(130);
}

void remove_temp_files_on_interrupt(int argc, char** argv) {
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    for (const char* flag : {"-o", "--output", "--report", "--labels", "--gt", "--render"}) {
      const std::string f = flag;
      if (a == f && i + 1 < argc) temp_files.push_back(argv[i + 1] + suffix);
      else if (a.rfind(f + "=", 0) == 0) temp_files.push_back(a.substr(f.size() + 1) + suffix);
    }
  }
  for (int sig : {SIGINT, SIGTERM}) {
    // A signal ignored by whoever started us (nohup, a background job) stays ignored.
    if (std::signal(sig, on_interrupt) == SIG_IGN) std::signal(sig, SIG_IGN);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sharplines: closed sharp feature lines from point clouds (Demarsin et al. 2007)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sharplines 0.1.0");
  sharplines::app::add_generate(app);
  sharplines::app::add_eval(app);
  sharplines::app::add_segment(app);
  sharplines::app::add_detect(app);
  sharplines::app::add_render(app);
  remove_temp_files_on_interrupt(argc, argv);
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
