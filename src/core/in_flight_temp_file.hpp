// The list of temporary files being written that remove_in_flight_temp_files (atomic_file.hpp)
// empties: write_file_atomically and StagedFiles list their temporary files here while they
// write. Internal to src/core (and its test).
#pragma once

#include <filesystem>

namespace sharplines {

// Lists `temp` as a file being written until destroyed. Up to 32 at a time (beyond, or for a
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

}  // namespace sharplines
