// STEP output of a fitted curve network, with OpenCASCADE: the optional component
// sharplines_step (CMake option SHARPLINES_STEP; built only where OpenCASCADE is found, and
// then the CLI is compiled with SHARPLINES_HAVE_STEP).
#pragma once

#include "sharplines/fit.hpp"
#include "sharplines/io.hpp"

#include <filesystem>
#include <string>

namespace sharplines {

// STEP AP214 wireframe: one vertex per shared point of `result`, one edge per primitive
// (line, circle arc or full circle, B-spline curve) on those vertices, one wire per fitted
// curve (closed when the curve is), all in one compound. Throws InputError naming the file
// when OpenCASCADE fails to translate or write it.
std::string step_text(const FitResult& result, const std::string& file_name);
void write_step(const std::filesystem::path& path, const FitResult& result, const WriteOptions& options = {});

}  // namespace sharplines
