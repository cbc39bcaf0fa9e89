#include "sharplines/eval.hpp"

#include "sharplines/error.hpp"
#include "sharplines/io.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

namespace sharplines {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The readers' messages for a missing file or a folder (io_util.cpp), so eval speaks as detect does.
std::ifstream open(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "file does not exist");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string(), "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open for reading");
  return in;
}

// The PLY header is text even in binary files; a line file declares an `edge` element.
bool ply_has_edges(const std::filesystem::path& path) {
  std::ifstream in = open(path);
  std::string line;
  for (int n = 0; n < 100000 && std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string a, b;
    words >> a >> b;
    if (a == "end_header") return false;
    if (a == "element" && b == "edge") return true;
  }
  return false;
}

// An OBJ with `l` lines, or with no vertex at all: the empty lines file `detect` writes for
// a part without features is an empty set of lines, not a point file lacking points.
bool obj_has_lines(const std::filesystem::path& path) {
  std::ifstream in = open(path);
  std::string line;
  bool vertices = false;
  const auto starts = [](const std::string& text, std::size_t i, char c) {
    return text[i] == c && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\t');
  };
  while (std::getline(in, line)) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos) continue;
    if (starts(line, i, 'l')) return true;
    vertices = vertices || starts(line, i, 'v');
  }
  return !vertices;
}

}  // namespace

bool is_line_file(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".ply") return ply_has_edges(path);
  if (ext == ".obj") return obj_has_lines(path);
  return false;
}

EvalResult evaluate_files(const std::filesystem::path& predicted, const std::filesystem::path& gt_path,
                          const EvalOptions& options) {
  const Curves gt = read_curves(gt_path);
  // Say which file lacks the spacing rather than the library's file-less message.
  if (options.tolerance == 0 && !(gt.spacing > 0))
    throw InputError(gt_path.string(), "records no point spacing (no '# spacing' line); give a tolerance with --tol");
  try {
    if (is_line_file(predicted)) return evaluate_curves(read_curves(predicted), gt, options);
    const PointsWithProperty read = read_points_with_property(predicted, "sharp");
    std::vector<Vec3> sharp;
    if (read.property.empty()) {
      sharp = read.cloud.points;
    } else {
      for (std::size_t i = 0; i < read.cloud.size() && i < read.property.size(); ++i)
        if (read.property[i] != 0) sharp.push_back(read.cloud.points[i]);
    }
    return evaluate_points(sharp, gt, options);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    // Content problems found while scoring (bad index, non-finite value) belong to the
    // inputs; the message says which side, the files are named here.
    throw InputError(predicted.string() + " vs " + gt_path.string(), e.reason());
  }
}

}  // namespace sharplines
