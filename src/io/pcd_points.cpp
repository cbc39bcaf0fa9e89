// PCD point clouds (ascii and binary; binary_compressed is refused).
#include "io/io_util.hpp"

namespace sharplines::io_detail {

RawPoints read_pcd_points(std::string_view, const std::string& file, const std::string&,
                          const ReadOptions&) {
  throw InputError(file, "PCD reading is not implemented yet");
}

}  // namespace sharplines::io_detail
