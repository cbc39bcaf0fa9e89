// read_points: picks the format reader by extension.
#include "io/io_util.hpp"

#include <algorithm>
#include <cctype>

namespace sharplines {

std::string point_format_names(const char* separator) {
  std::string out;
  for (const char* name : {"ply", "xyz", "txt", "csv", "asc", "pts", "xyzn", "xyzrgb", "pcd", "obj", "las", "off", "stl"})
    out += (out.empty() ? "" : separator) + std::string(name);
  return out;
}

PointsWithProperty read_points_with_property(const std::filesystem::path& path,
                                             const std::string& property,
                                             const ReadOptions& options, ReadStats* stats) {
  using namespace io_detail;
  // `-` is standard input, read whole; it has no extension, so --format must name the format.
  const bool from_stdin = path == "-";
  const std::string file = from_stdin ? std::string("<stdin>") : path.string();
  if (from_stdin && options.format.empty())
    throw InputError(file, "reading points from stdin (-) needs --format NAME (" + point_format_names() + ")");
  std::error_code ec;
  if (!from_stdin && std::filesystem::is_directory(path, ec)) throw InputError(file, "is a folder, not a point file");
  // --format names the format when the extension does not (or says something else).
  std::string ext = options.format.empty() ? lower_extension(path) : "." + options.format;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".laz")
    throw InputError(file, "compressed LAS (LAZ) is not supported: no Debian library decodes it; decompress it "
                           "first (laszip -i IN.laz -o OUT.las, or pdal translate)");
  if (ext == ".e57")
    throw InputError(file, "E57 is not supported: no Debian library reads it; export it as PLY, LAS or PCD "
                           "(CloudCompare, pdal translate)");
  const bool ply = ext == ".ply", pcd = ext == ".pcd", obj = ext == ".obj", las = ext == ".las";
  const bool mesh = ext == ".off" || ext == ".stl";
  const bool text = ext == ".xyz" || ext == ".txt" || ext == ".csv" || ext == ".asc" || ext == ".pts" ||
                    ext == ".xyzn" || ext == ".xyzrgb";
  if (!ply && !pcd && !obj && !las && !mesh && !text) {
    if (!options.format.empty())
      throw InputError(file, "unknown --format '" + options.format + "' (expected " + point_format_names() + ")");
    throw InputError(file, "unknown point format '" + ext + "' (expected ." + point_format_names(" .") +
                               "; --format names the format of a file with another extension)");
  }
  const FileBuffer buf = from_stdin ? read_stdin(file) : read_whole_file(path);
  RawPoints raw = ply   ? read_ply_points(buf.view(), file, property, options)
                  : pcd ? read_pcd_points(buf.view(), file, property, options)
                  : obj ? read_obj_points(buf.view(), file, options)
                  : las ? read_las_points(buf.view(), file, options)
                  : mesh ? read_mesh_points(buf.view(), file, ext, options)
                        : read_text_points(buf.view(), file, options);
  return finish_points(std::move(raw), file, options, stats);
}

PointCloud read_points(const std::filesystem::path& path, const ReadOptions& options,
                       ReadStats* stats) {
  return read_points_with_property(path, "", options, stats).cloud;
}

}  // namespace sharplines
