// sharplines: closed sharp feature lines from point clouds.
// Exit codes: 0 done, 2 bad input or usage, 1 internal failure, 130 interrupted (README).
#include "commands.hpp"
#include "huge_pages.hpp"

#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <vector>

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

// Levenshtein distance, for naming the command a typo meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "unknown command 'detetc'; did you mean 'detect'?" when the first word is no command: a
// command within 2 edits (a swapped pair is 2), else the list of commands.
std::string unknown_command_message(const CLI::App& app, const std::string& word) {
  std::string best, all;
  std::size_t best_distance = 3;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& name = sub->get_name();
    all += (all.empty() ? "" : ", ") + name;
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance) best_distance = d, best = name;
  }
  return "unknown command '" + word + "'; " + (best.empty() ? "the commands are " + all : "did you mean '" + best + "'?");
}

}  // namespace

namespace sharplines::app {

// Messages quote file content and names: bytes that would move the cursor, recolour or
// garble the terminal (control characters, invalid UTF-8) are written as \xNN.
std::string printable(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool valid = len > 0 && i + len <= s.size() && (len == 1 || c >= 0xc2);
    for (std::size_t k = 1; valid && k < len; ++k) valid = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    if (valid && len == 1 && (c < 0x20 || c == 0x7f)) valid = false;
    if (valid) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      ++i;
    }
  }
  return out;
}

}  // namespace sharplines::app

namespace {

using sharplines::app::printable;

}  // namespace

int main(int argc, char** argv) {
  sharplines::app::restart_with_huge_pages(argv);
  sharplines::app::give_large_blocks_back();
  CLI::App app{"sharplines: closed sharp feature lines from point clouds (Demarsin et al. 2007)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sharplines 0.1.0");
  sharplines::app::add_generate(app);
  sharplines::app::add_sample(app);
  sharplines::app::add_eval(app);
  sharplines::app::add_segment(app);
  sharplines::app::add_detect(app);
  sharplines::app::add_render(app);
  sharplines::app::add_view(app);
  sharplines::app::add_fit(app);
  exit_cleanly_on_interrupt();
  const auto subcommands = app.get_subcommands([](const CLI::App*) { return true; });
  const auto is_command = [&](const char* w) {
    return std::any_of(subcommands.begin(), subcommands.end(), [&](const CLI::App* c) { return c->get_name() == w; });
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::cerr << "sharplines: " << printable(unknown_command_message(app, argv[1])) << " (see --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sharplines: " << printable(e.what()) << " (see --help)\n";
    return 2;
  } catch (const sharplines::InputError& e) {
    std::cerr << "sharplines: error: " << printable(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "sharplines: internal error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sharplines: internal error: " << printable(e.what()) << "\n";
    return 1;
  }
  return 0;
}
