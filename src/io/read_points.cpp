// read_points: picks the format reader by extension.
#include "io/io_util.hpp"

namespace sharplines {

PointsWithProperty read_points_with_property(const std::filesystem::path& path,
                                             const std::string& property,
                                             const ReadOptions& options, ReadStats* stats) {
  using namespace io_detail;
  const std::string file = path.string();
  const std::string ext = lower_extension(path);
  const bool ply = ext == ".ply", pcd = ext == ".pcd", obj = ext == ".obj";
  const bool text = ext == ".xyz" || ext == ".txt" || ext == ".csv";
  if (!ply && !pcd && !obj && !text)
    throw InputError(file, "unknown point format '" + ext + "' (expected .ply .xyz .txt .csv .pcd .obj)");
  const FileBuffer buf = read_whole_file(path);
  RawPoints raw = ply   ? read_ply_points(buf.view(), file, property, options)
                  : pcd ? read_pcd_points(buf.view(), file, property, options)
                  : obj ? read_obj_points(buf.view(), file, options)
                        : read_text_points(buf.view(), file, options);
  return finish_points(std::move(raw), file, options, stats);
}

PointCloud read_points(const std::filesystem::path& path, const ReadOptions& options,
                       ReadStats* stats) {
  return read_points_with_property(path, "", options, stats).cloud;
}

}  // namespace sharplines
