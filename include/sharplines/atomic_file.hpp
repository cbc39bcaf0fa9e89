// The one way sharplines writes a file: to `<target>.tmp-<pid>` beside it, renamed onto the
// target when complete, so a failed or interrupted write never leaves a partial or clobbered
// output. The temporary files of writes in progress are listed where a signal handler can
// remove them (the command line's Ctrl-C handler does).
#pragma once

#include <filesystem>
#include <string_view>

namespace sharplines {

// Throws InputError naming `target` when its folder does not exist, it is a folder, or the
// write or the rename fails; the temporary file is removed on every failure.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Lists `temp` as a file being written until destroyed. Up to 16 at a time (beyond, or for a
// path of 4096 bytes or more, the file is simply not listed).
class InFlightTempFile {
 public:
  explicit InFlightTempFile(const std::filesystem::path& temp);
  ~InFlightTempFile();
  InFlightTempFile(const InFlightTempFile&) = delete;
  InFlightTempFile& operator=(const InFlightTempFile&) = delete;

 private:
  int slot_ = -1;
};

// Removes every listed temporary file. Async-signal-safe: for a signal handler.
void remove_in_flight_temp_files() noexcept;

}  // namespace sharplines
