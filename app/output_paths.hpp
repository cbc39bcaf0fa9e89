// The outputs of one command: every target checked before any work (a bad one fails fast,
// exit 2, never after minutes of computation), none of them one of the inputs, and all
// written together at the end, or none (README, "Exit codes"); and the small checks the
// commands share.
#pragma once

#include "sharplines/atomic_file.hpp"
#include "sharplines/io.hpp"
#include "sharplines/types.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace sharplines::app {

// Every command's outputs go through one OutputSet:
//   OutputSet out({input});
//   out.add_file(o.output, {".obj", ".ply"});     // before the work: throws InputError
//   ... the work ...
//   write_curves(o.output, curves, out.options());  // staged, not yet in place
//   out.commit();                                   // all outputs appear at once
// A set destroyed before commit() (any exception) removes what it staged and the folders
// it created, so a failed run leaves every target as it was.
class OutputSet {
 public:
  explicit OutputSet(std::vector<std::filesystem::path> inputs, Precision precision = Precision::automatic);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Throws InputError unless `path` has one of `extensions` (lower case, with the dot), its
  // folder exists and can be written, it is not a folder, and it is neither an input nor
  // another output of the set.
  void add_file(const std::filesystem::path& path, std::initializer_list<const char*> extensions);
  // A folder that receives files (--stages): created when missing (and removed again if the
  // run fails while it is empty); throws InputError when it is a file or cannot be written.
  void add_folder(const std::filesystem::path& path);
  // Throws InputError when `path` is one of the inputs: for files named only once the run
  // is under way (the --stages files).
  void check_not_input(const std::filesystem::path& path) const;

  // For the writers: stage into this set, with the command's --precision.
  WriteOptions options() { return {precision_, &staged_}; }
  StagedFiles& staged() { return staged_; }
  // Renames every staged output into place.
  void commit();

 private:
  std::vector<std::filesystem::path> inputs_, outputs_, created_folders_;
  Precision precision_;
  StagedFiles staged_;
  bool committed_ = false;
};

// True when `a` and `b` are the same file: the same device and inode when both exist (a
// hard link, a symbolic link, `./x` and `x`), else the same canonical path.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Parses --precision: auto, float or double. Throws InputError otherwise.
Precision parse_precision(const std::string& text);

// Throws InputError unless `path` has one of `extensions` (lower case, with the dot) and
// its folder exists and can be written (OutputSet::add_file without the set).
void check_output_file(const std::filesystem::path& path, std::initializer_list<const char*> extensions);
// Writes text to a temporary file beside `path` and renames it into place (or stages it).
void write_text_file(const std::filesystem::path& path, const std::string& text, StagedFiles* staged = nullptr);

}  // namespace sharplines::app
