// Checks on output paths done before any work, so a bad one fails fast (exit 2) and never
// after minutes of computation; and the small writers the commands share.
#pragma once

#include "sharplines/types.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>

namespace sharplines::app {

// Throws InputError unless `path` has one of `extensions` (lower case, with the dot) and
// its folder exists.
void check_output_file(const std::filesystem::path& path, std::initializer_list<const char*> extensions);
// Throws InputError unless `path` is an existing folder.
void check_output_folder(const std::filesystem::path& path);
// Throws InputError when the cloud has fewer points than the method needs.
void check_enough_points(const std::filesystem::path& input, const PointCloud& cloud);
// Writes text to a temporary file beside `path` and renames it into place.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace sharplines::app
