#include "sharplines/atomic_file.hpp"

#include "sharplines/error.hpp"

#include "core/in_flight_temp_file.hpp"

#include <algorithm>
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
constexpr int slot_count = 32;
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

namespace {

fs::path temp_path_of(const fs::path& target) {
  fs::path tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  return tmp;
}

void check_target(const fs::path& target) {
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(target.string(), "output folder does not exist");
  if (fs::is_directory(target, ec)) throw InputError(target.string(), "is a folder");
}

// Writes `content` whole to `tmp`; removes it and throws InputError naming `target` on failure.
void write_whole(const fs::path& target, const fs::path& tmp, std::string_view content) {
  const std::string name = target.string();
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (!f) throw InputError(name, std::string("cannot write: ") + std::strerror(errno));
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  ok = (std::fflush(f) == 0) && ok;
  const int saved_errno = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(name, std::string("write failed: ") + std::strerror(saved_errno));
  }
}

void rename_into_place(const fs::path& tmp, const fs::path& target) {
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(target.string(), "cannot rename the temporary file onto it: " + ec.message());
  }
}

}  // namespace

void write_file_atomically(const fs::path& target, std::string_view content) {
  check_target(target);
  const fs::path tmp = temp_path_of(target);
  const InFlightTempFile listed_while_written(tmp);
  write_whole(target, tmp, content);
  rename_into_place(tmp, target);
}

struct StagedFiles::Entry {
  fs::path target, temp;
  InFlightTempFile in_flight;
  Entry(fs::path t, fs::path tmp) : target(std::move(t)), temp(std::move(tmp)), in_flight(temp) {}
};

StagedFiles::StagedFiles() = default;

StagedFiles::~StagedFiles() { discard(); }

void StagedFiles::discard() noexcept {
  for (const auto& e : entries_) {
    std::error_code ec;
    fs::remove(e->temp, ec);
  }
  entries_.clear();
}

void StagedFiles::write(const fs::path& target, std::string_view content) {
  check_target(target);
  const fs::path tmp = temp_path_of(target);
  auto same = [&](const std::unique_ptr<Entry>& e) { return e->temp == tmp; };
  auto it = std::find_if(entries_.begin(), entries_.end(), same);
  if (it == entries_.end()) {
    entries_.push_back(std::make_unique<Entry>(target, tmp));
    it = entries_.end() - 1;
  }
  try {
    write_whole(target, tmp, content);
  } catch (...) {
    entries_.erase(it);
    throw;
  }
}

void StagedFiles::commit() {
  // The folders again first: one removed during the run fails here, before any rename.
  for (const auto& e : entries_) check_target(e->target);
  while (!entries_.empty()) {
    rename_into_place(entries_.front()->temp, entries_.front()->target);
    entries_.erase(entries_.begin());
  }
}

}  // namespace sharplines
