// CAD exchange files of a fitted curve network (fit.hpp): DXF, written by sharplines itself.
// STEP (OpenCASCADE) is the optional component sharplines_step: sharplines/step.hpp.
#pragma once

#include "sharplines/fit.hpp"
#include "sharplines/io.hpp"

#include <filesystem>
#include <string>

namespace sharplines {

// ASCII DXF R2000 (AC1015), 3D: LINE, ARC and CIRCLE in their object coordinate system (the
// extrusion direction is the arc's normal; centre and angles follow AutoCAD's arbitrary-axis
// rule), SPLINE (cubic, clamped knots, control points in world coordinates); layers `sharp`,
// `border` and `ambiguous`. Coordinates written so that they read back exactly.
std::string dxf_text(const FitResult& result);
void write_dxf(const std::filesystem::path& path, const FitResult& result, const WriteOptions& options = {});

}  // namespace sharplines
