// Reading and writing point clouds and line files.
//
// Points: PLY (ascii, binary little/big endian), text (.xyz .txt .csv .asc .pts .xyzn
// .xyzrgb), PCD (ascii, binary, binary_compressed), OBJ (`v` lines), LAS (1.0-1.4,
// uncompressed), OFF and STL (the mesh's vertices). Lines: OBJ (`v` then `l`, grouped `g sharp` / `g border` /
// `g ambiguous`), PLY (vertex +
// edge elements, with a `kind` and a `curve` per edge), VTK XML PolyData (written only).
//
// Every reader throws InputError naming the file and what is wrong. Every writer writes a
// temporary file beside the target and renames it when complete, so a failed write never
// leaves a partial or clobbered output.
#pragma once

#include "sharplines/atomic_file.hpp"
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
  // The format, when not the extension's: one of point_format_names() (no dot), "" = by extension.
  std::string format;
};

// The point formats read_points knows, by extension without the dot: "ply, xyz, ..., obj".
std::string point_format_names(const char* separator = ", ");

// What a reader dropped; the counts are added to, so one ReadStats can span several reads.
struct ReadStats {
  std::uint64_t dropped_non_finite = 0;  // points dropped because a coordinate was NaN/inf
};

// Reads the points of any supported format, chosen by extension (case-insensitive):
//   .ply  ascii / binary little / big endian; x y z of any scalar type, other properties,
//         lists and other elements (before or after the vertices) skipped;
//   .xyz .txt .csv .asc .pts .xyzn .xyzrgb  whitespace, comma or semicolon separated; x y z
//         are the first three columns, or the columns a first header line names x, y, z;
//         # comments skipped; a count line (one whole number before the first point, as
//         CloudCompare's -ADD_PTS_COUNT and Leica .pts write) must match the points read;
//         Leica multi-scan .pts: several blocks, each a count line then its points, all read;
//   .pcd  ascii, binary or binary_compressed; .obj  the `v` lines;
//   .las  LAS 1.0-1.4 uncompressed, scale and offset applied (.laz and .e57 refused by name);
//   .off  the vertices (read_mesh's decoder; faces may be absent);
//   .stl  ascii or binary: the triangles' corners, each distinct position once, first met first.
// The path `-` is standard input, read to its end; options.format must then name the format
// (errors name the file "<stdin>").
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

// How binary outputs store coordinates. Most readers (PCL's loadPLYFile<PointXYZ>, many
// viewers) expect float and read double x y z as zeros, so `automatic` writes float
// whenever it loses nothing that matters (float_is_enough) and double otherwise.
enum class Precision : std::uint8_t { automatic, float32, float64 };

// The rule of Precision::automatic: true when every coordinate, rounded to float, moves by
// at most 1e-6 of the points' extent (the diagonal of their bounding box), i.e. a millionth
// of the part; false for an offset cloud (a part 2 wide at 1e7 moves by up to 0.5), a
// coordinate beyond float's range, or points all at one place that float does not hold
// exactly.
bool float_is_enough(const std::vector<Vec3>& points);
// float32 or float64: what `precision` means for these points.
Precision resolve_precision(Precision precision, const std::vector<Vec3>& points);

struct WriteOptions {
  Precision precision = Precision::automatic;
  // When set, the file is staged there and appears only when the set commits (all the
  // outputs of one run together, or none).
  StagedFiles* staged = nullptr;
};

// Binary little-endian PLY; x y z as float or double (options.precision).
void write_points_ply(const std::filesystem::path& path, const PointCloud& cloud,
                      const PointAttributes& attributes = {}, const WriteOptions& options = {});

// Writes lines as OBJ, PLY or VTK XML PolyData (.vtp), chosen by extension (README,
// "Formats"); `kind` is 0 sharp, 1 border; PLY and .vtp carry each edge's (cell's) curve
// index. OBJ records `# spacing S` when known; its text holds every double exactly, so
// options.precision applies to PLY and .vtp. read_curves does not read .vtp.
void write_curves(const std::filesystem::path& path, const Curves& curves, const WriteOptions& options = {});

// Reads a line file written by write_curves (or by MeshLab, CloudCompare, Blender: OBJ
// `l` lines; PLY edge elements). OBJ: `g sharp` / `g border` / `g ambiguous` set the kind
// (other groups are sharp), 1-based or negative indices, a repeated first index closes the curve. PLY: curves
// are the runs of consecutive edges that continue each other (same kind, the same `curve`
// index when the file has one, one edge's vertex2 is the next one's vertex1), closed when
// a run returns to its start; `kind` 1 is border, 2 ambiguous, anything else (or no `kind`) sharp.
Curves read_curves(const std::filesystem::path& path);

// The OBJ text write_curves writes for a .obj file (for `-o -`: lines on stdout).
std::string obj_text(const Curves& curves);

// True when the extension is one read_curves understands (.obj, .ply).
bool is_curve_file(const std::filesystem::path& path);

}  // namespace sharplines
