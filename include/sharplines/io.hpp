// Reading and writing point clouds and line files.
//
// Points: PLY (ascii, binary little/big endian), text (.xyz .txt .csv), PCD (ascii,
// binary), OBJ (`v` lines). Lines: OBJ (`v` then `l`, grouped `g sharp` / `g border` /
// `g ambiguous`) and PLY (vertex + edge elements, with a `kind` per edge).
//
// Every reader throws InputError naming the file and what is wrong. Every writer writes a
// temporary file beside the target and renames it when complete, so a failed write never
// leaves a partial or clobbered output.
#pragma once

#include "sharplines/types.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sharplines {

struct ReadOptions {
  // NaN or infinite coordinates are an error instead of being dropped with a warning.
  bool strict = false;
  // Refuse clouds with more points than this before allocating for them.
  std::uint64_t max_points = 200'000'000;
};

// What a reader dropped; the counts are added to, so one ReadStats can span several reads.
struct ReadStats {
  std::uint64_t dropped_non_finite = 0;  // points dropped because a coordinate was NaN/inf
};

// Reads the points of any supported format, chosen by extension (case-insensitive):
//   .ply  ascii / binary little / big endian; x y z of any scalar type, other properties,
//         lists and other elements (before or after the vertices) skipped;
//   .xyz .txt .csv  whitespace, comma or semicolon separated; x y z are the first three
//         columns, or the columns a first header line names x, y, z; # comments skipped;
//   .pcd  ascii or binary (binary_compressed refused); .obj  the `v` lines.
// Throws InputError (file + reason) for a missing, empty, truncated or malformed file, an
// unknown extension, a count above options.max_points, or no points at all.
PointCloud read_points(const std::filesystem::path& path, const ReadOptions& options = {},
                       ReadStats* stats = nullptr);

// Reads the points and one scalar vertex property by name (e.g. "sharp" or "cluster"),
// aligned with the points (rows dropped for NaN are dropped from both). The property is
// empty when the file does not have it; only PLY and PCD carry named properties.
struct PointsWithProperty {
  PointCloud cloud;
  std::vector<double> property;
};
PointsWithProperty read_points_with_property(const std::filesystem::path& path,
                                             const std::string& property,
                                             const ReadOptions& options = {},
                                             ReadStats* stats = nullptr);

// Per-point attributes written beside the coordinates; empty vectors are not written.
struct PointAttributes {
  std::vector<Vec3> normals;                  // nx ny nz (float)
  std::vector<std::int32_t> cluster;          // cluster (int)
  std::vector<std::uint8_t> small;            // small (uchar, 0/1)
  std::vector<std::uint8_t> border;           // border (uchar, 0/1)
  std::vector<std::uint8_t> sharp;            // sharp (uchar, 0/1): point-detector output
  std::vector<std::array<std::uint8_t, 3>> rgb;  // red green blue (uchar)
};

// Binary little-endian PLY, coordinates as double.
void write_points_ply(const std::filesystem::path& path, const PointCloud& cloud,
                      const PointAttributes& attributes = {});

// Writes lines as OBJ or PLY, chosen by extension. OBJ records `# spacing S` when known.
void write_curves(const std::filesystem::path& path, const Curves& curves);

// Reads a line file written by write_curves (or by MeshLab, CloudCompare, Blender: OBJ
// `l` lines; PLY edge elements). OBJ: `g sharp` / `g border` / `g ambiguous` set the kind
// (other groups are sharp), 1-based or negative indices, a repeated first index closes the curve. PLY: curves
// are the runs of consecutive edges that continue each other (same kind, one edge's
// vertex2 is the next one's vertex1), closed when a run returns to its start; `kind` 1 is
// border, 2 ambiguous, anything else (or no `kind`) sharp.
Curves read_curves(const std::filesystem::path& path);

// True when the extension is one read_curves understands (.obj, .ply).
bool is_curve_file(const std::filesystem::path& path);

}  // namespace sharplines
