// The one way sharplines writes a file: to `<target>.tmp-<pid>` beside it, renamed onto the
// target when complete, so a failed or interrupted write never leaves a partial or clobbered
// output (the command line's Ctrl-C handler removes the temporary file).
#pragma once

#include <filesystem>
#include <string_view>

namespace sharplines {

// Throws InputError naming `target` when its folder does not exist, it is a folder, or the
// write or the rename fails; the temporary file is removed on every failure.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace sharplines
