#include "output_paths.hpp"

#include "sharplines/atomic_file.hpp"
#include "sharplines/error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sharplines::app {

namespace fs = std::filesystem;

static std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

void check_output_file(const fs::path& path, std::initializer_list<const char*> extensions) {
  const std::string ext = lower_extension(path);
  if (std::none_of(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; })) {
    std::string list;
    for (const char* e : extensions) list += std::string(list.empty() ? "" : " ") + e;
    throw InputError(path.string(), "unknown output format '" + ext + "' (expected " + list + ")");
  }
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(path.string(), "output folder does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "is a folder, not a file");
}

void check_output_folder(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) throw InputError(path.string(), "output folder does not exist");
}

void check_enough_points(const fs::path& input, const PointCloud& cloud) {
  constexpr std::size_t minimum = 4;  // a plane fit and a ring need at least 3 other points
  if (cloud.size() < minimum)
    throw InputError(input.string(), "has " + std::to_string(cloud.size()) +
                                         " usable points; the method needs at least " +
                                         std::to_string(minimum));
}

void write_text_file(const fs::path& path, const std::string& text) { write_file_atomically(path, text); }

}  // namespace sharplines::app
