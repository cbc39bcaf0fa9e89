#include "sharplines/atomic_file.hpp"

#include "sharplines/error.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include <unistd.h>

namespace sharplines {

namespace fs = std::filesystem;

namespace {

// Fixed slots, so that the signal handler neither allocates nor reads freed memory: a slot's
// path is written while it is `claimed` and read by the handler only while it is `listed`.
enum SlotState : int { free_slot = 0, claimed = 1, listed = 2 };
constexpr int slot_count = 16;
constexpr std::size_t path_bytes = 4096;
std::array<std::atomic<int>, slot_count> slot_state{};
std::array<std::array<char, path_bytes>, slot_count> slot_path{};

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

}  // namespace

InFlightTempFile::InFlightTempFile(const fs::path& temp) {
  const std::string& p = temp.native();
  if (p.size() >= path_bytes) return;
  for (int s = 0; s < slot_count; ++s) {
    int expected = free_slot;
    if (slot_state[s].compare_exchange_strong(expected, claimed)) {
      std::memcpy(slot_path[s].data(), p.c_str(), p.size() + 1);
      slot_state[s].store(listed);
      slot_ = s;
      return;
    }
  }
}

InFlightTempFile::~InFlightTempFile() {
  if (slot_ >= 0) slot_state[slot_].store(free_slot);
}

void remove_in_flight_temp_files() noexcept {
  for (int s = 0; s < slot_count; ++s)
    if (slot_state[s].load() == listed) ::unlink(slot_path[s].data());
}

void write_file_atomically(const fs::path& target, std::string_view content) {
  const std::string name = target.string();
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(name, "output folder does not exist");
  if (fs::is_directory(target, ec)) throw InputError(name, "is a folder");

  fs::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  const InFlightTempFile listed_while_written(tmp);
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (!f) throw InputError(name, std::string("cannot write: ") + std::strerror(errno));
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  ok = (std::fflush(f) == 0) && ok;
  const int saved_errno = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    fs::remove(tmp, ec);
    throw InputError(name, std::string("write failed: ") + std::strerror(saved_errno));
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(name, "cannot rename the temporary file onto it: " + ec.message());
  }
}

}  // namespace sharplines
