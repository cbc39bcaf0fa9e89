#include "output_paths.hpp"

#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include <sys/stat.h>
#include <unistd.h>

namespace sharplines::app {

namespace fs = std::filesystem;

static std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

static fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

void check_output_file(const fs::path& path, std::initializer_list<const char*> extensions) {
  const std::string ext = lower_extension(path);
  if (std::none_of(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; })) {
    std::string list;
    for (const char* e : extensions) list += std::string(list.empty() ? "" : " ") + e;
    throw InputError(path.string(), "unknown output format '" + ext + "' (expected " + list + ")");
  }
  const fs::path folder = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(path.string(), "output folder does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "is a folder, not a file");
  // The temporary file is made in the folder and renamed onto the target: the folder must
  // be writable, whether or not the target exists.
  if (::access(folder.c_str(), W_OK | X_OK) != 0) throw InputError(path.string(), "output folder is not writable");
}

bool same_file(const fs::path& a, const fs::path& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), ea), cb = fs::weakly_canonical(fs::absolute(b), eb);
  return !ea && !eb && ca == cb;
}

OutputSet::OutputSet(std::vector<fs::path> inputs, Precision precision)
    : inputs_(std::move(inputs)), precision_(precision) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  staged_.discard();  // then a folder made for this run goes if it is empty
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    std::error_code ec;
    if (fs::is_empty(*it, ec) && !ec) fs::remove(*it, ec);
  }
}

void OutputSet::check_not_input(const fs::path& path) const {
  for (const fs::path& in : inputs_)
    if (same_file(path, in))
      throw InputError(path.string(), "is the input " + in.string() + "; refusing to overwrite it");
}

static void refuse_stdout(const fs::path& path) {
  if (path == "-")
    throw InputError("-", "this output cannot be streamed to stdout; only detect's -o - (OBJ lines) can");
}

void OutputSet::add_file(const fs::path& path, std::initializer_list<const char*> extensions) {
  refuse_stdout(path);
  check_not_input(path);  // first: "is the input" says more than a wrong extension would
  check_output_file(path, extensions);
  for (const fs::path& out : outputs_)
    if (same_file(path, out)) throw InputError(path.string(), "is given twice as an output (also " + out.string() + ")");
  outputs_.push_back(path);
}

void OutputSet::add_folder(const fs::path& path) {
  if (path == "-") throw InputError("-", "a folder (--stages) cannot be streamed to stdout; name a folder");
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    // Create the missing levels one by one, so a failed run can remove exactly those.
    std::vector<fs::path> missing;
    for (fs::path p = fs::absolute(path); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (!fs::create_directory(*it, ec) && ec)
        throw InputError(path.string(), "cannot create the folder: " + ec.message());
      created_folders_.push_back(*it);
    }
  }
  if (!fs::is_directory(path, ec)) throw InputError(path.string(), "is a file, not a folder");
  if (::access(path.c_str(), W_OK | X_OK) != 0) throw InputError(path.string(), "folder is not writable");
}

void OutputSet::commit() {
  staged_.commit();
  committed_ = true;
}

Precision parse_precision(const std::string& text) {
  if (text == "auto") return Precision::automatic;
  if (text == "float") return Precision::float32;
  if (text == "double") return Precision::float64;
  throw InputError("", "unknown --precision '" + text + "' (expected auto, float or double)");
}

void write_text_file(const fs::path& path, const std::string& text, StagedFiles* staged) {
  if (staged)
    staged->write(path, text);
  else
    write_file_atomically(path, text);
}

}  // namespace sharplines::app
