#include "memory_check.hpp"

#include "sharplines/error.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <sys/resource.h>

namespace sharplines::app {

namespace {

// Caps the address space at what it is now plus `available`, and one glibc arena's 64 MiB
// reservation per worker thread (address space reserved, not memory used), never raising a
// limit already set (ulimit -v).
void cap_address_space(std::uint64_t available, int threads) {
  const std::optional<std::uint64_t> now = address_space_bytes();
  if (!now) return;
  const unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
  const std::uint64_t cap = *now + available + std::uint64_t{workers} * 64 * 1024 * 1024;
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0) return;
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur <= cap) return;
  limit.rlim_cur = cap;
  ::setrlimit(RLIMIT_AS, &limit);
}

}  // namespace

void add_force_option(CLI::App* cmd, bool& force) {
  cmd->add_flag("--force", force,
                "Run even when the memory estimate exceeds the available memory; running out then ends "
                "with exit 1 and no output (README, Limits)");
}

void check_memory_or_force(const std::string& file, std::uint64_t points, const Params& params,
                           const RunShape& shape, bool force) {
  const MemoryRoom room = memory_room();
  RunShape with_file = shape;
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (!ec) with_file.file_bytes = bytes;
  try {
    check_memory(file, points, params, with_file, room.available, room.held);
  } catch (const InputError& e) {
    if (!force) throw;
    std::string what = e.what();
    what = what.substr(0, what.find("; --force"));
    std::cerr << "sharplines: warning: " << what << "; running anyway (--force)\n";
    cap_address_space(*room.available, params.threads);
  }
}

}  // namespace sharplines::app
