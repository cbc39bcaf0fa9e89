// The one way sharplines writes a file: to `<target>.tmp-<pid>` beside it, renamed onto the
// target when complete, so a failed or interrupted write never leaves a partial or clobbered
// output. The temporary files of writes in progress are listed where a signal handler can
// remove them (the command line's Ctrl-C handler does).
#pragma once

#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace sharplines {

// Throws InputError naming `target` when its folder does not exist, it is a folder, or the
// write or the rename fails; the temporary file is removed on every failure.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// The outputs of one run, all or none: write() puts each file whole into its temporary file
// beside the target (listed for the interrupt handler), commit() renames them all into
// place. A set destroyed before commit() (a late failure, an exception) removes its
// temporary files, so every target stays as it was: a run that fails writes nothing.
// Only a failing rename inside commit() itself (which checks the folders first) can leave
// the outputs renamed before it in place.
class StagedFiles {
 public:
  StagedFiles();
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Throws InputError naming `target` as write_file_atomically does; the target itself is
  // not touched. Writing the same target twice keeps the second content.
  void write(const std::filesystem::path& target, std::string_view content);
  // Renames every staged file onto its target, in the order first written. Throws
  // InputError when a rename fails (the staged files not yet renamed are removed).
  void commit();
  // Removes every staged file now (what the destructor does).
  void discard() noexcept;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry;
  std::vector<std::unique_ptr<Entry>> entries_;
};

// Removes every listed temporary file. Async-signal-safe: for a signal handler.
void remove_in_flight_temp_files() noexcept;

}  // namespace sharplines
