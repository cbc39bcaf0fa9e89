// STEP output of a fitted curve network, with OpenCASCADE: the optional plugin
// libsharplines_step.so (CMake option SHARPLINES_STEP; built only where OpenCASCADE is found,
// and then the tool is compiled with SHARPLINES_HAVE_STEP and loads the plugin, from beside
// itself, only when it writes STEP).
#pragma once

#include "sharplines/fit.hpp"

#include <string>

namespace sharplines {

// STEP AP214 wireframe: one vertex per shared point of `result`, one edge per primitive
// (line, circle arc or full circle, B-spline curve) on those vertices, one wire per fitted
// curve (closed when the curve is), all in one compound, one product. Throws InputError
// naming `file_name` when OpenCASCADE fails to translate or write it.
std::string step_text(const FitResult& result, const std::string& file_name);

}  // namespace sharplines

// The plugin's entry point, found with dlsym: *out = step_text(*result, file) (throws as it).
extern "C" void sharplines_step_text(const sharplines::FitResult* result, const char* file, std::string* out);
