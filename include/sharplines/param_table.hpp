// The one list of every parameter of Params: its key (the report's "parameters" object and
// --config use it, "<stage>.<field>"), its command-line option, the values it may take, and
// its help. The command line (app/param_options.cpp), Report::to_json, read_params_json and
// Params::validate() all walk this list, so a new parameter is one line here beside its field.
#pragma once

#include "sharplines/params.hpp"

#include <limits>
#include <string>
#include <string_view>

namespace sharplines {

// Which commands take a parameter: segment runs step 1, the outliers and the noise stage
// (ParamScope::segment: both commands); detect runs all (ParamScope::detect: detect only).
enum class ParamScope { segment, detect };

struct ParamSpec {
  std::string_view key;     // "step1.k"; the part before the dot is the nested struct
  std::string_view option;  // "--k"; booleans also take "--no-" + the rest
  ParamScope scope;
  // Numbers: the value must lie in [min, max], an end excluded when its flag says so; `rule`
  // says it in words for the error ("at least 3"). Booleans and names ignore these.
  double min, max;
  bool min_open, max_open;
  std::string_view rule;
  std::string_view help;
};

// Calls f(spec, field) for every parameter, in report order; field is a reference to the int,
// double, bool or SmoothMethod member of `params` (const when params is).
template <class P, class F>
void for_each_param(P& p, F&& f) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr ParamScope segment = ParamScope::segment, detect = ParamScope::detect;
  f(ParamSpec{"step1.k", "--k", segment, 3, inf, false, false, "at least 3",
              "Nearest neighbours the Delaunay 1-ring is built from (paper: 20)"},
    p.step1.k);
  f(ParamSpec{"step1.alpha_max_deg", "--alpha", segment, 0, 90, true, true, "between 0 and 90 degrees, exclusive",
              "Max angle, in degrees, between normals of adjacent points of one cluster (paper: 8; on noisy clouds "
              "derived from the normal noise, at most this, unless --alpha is given: then used as is)"},
    p.step1.alpha_max_deg);
  f(ParamSpec{"noise.threshold", "--noise-threshold", segment, -inf, inf, true, true, "a number (negative: never filter)",
              "Noise, in units of the median Delaunay edge less noise (report measure.edge_spacing, about 2.2 s; "
              "0.065 is about 0.14 s), above which normals are refitted and filtered (negative: never)"},
    p.noise.threshold);
  f(ParamSpec{"noise.support_rings", "--normal-support", segment, -1, 5, false, false,
              "between 1 and 5 rings (-1: automatic)",
              "Rings of the wider normal fit on noisy clouds (-1: 2 below --noise-light, 3 above)"},
    p.noise.support_rings);
  f(ParamSpec{"noise.iterations", "--normal-iterations", segment, -1, 1000, false, false,
              "between 0 and 1000 (-1: automatic)",
              "Bilateral normal passes on noisy clouds (-1: 5 below --noise-light, 20 above)"},
    p.noise.iterations);
  f(ParamSpec{"noise.light_below", "--noise-light", segment, 0, inf, false, true, "a number, 0 or more",
              "Noise, in the units of --noise-threshold (0.16 is about 0.35 s), below which the automatic "
              "--normal-support and --normal-iterations take the light recipe (2 rings, 5 passes)"},
    p.noise.light_below);
  f(ParamSpec{"noise.shift_rings", "--normal-shift", segment, -1, 5, false, false, "between 0 and 5 rings (-1: automatic)",
              "Rings searched for a shifted normal fit on noisy clouds (-1: automatic, 0: none)"},
    p.noise.shift_rings);
  f(ParamSpec{"noise.alpha_auto", "--alpha-auto", segment, 0, 0, false, false, "",
              "On noisy clouds, derive alpha from the normal noise (at most --alpha); --alpha turns it off"},
    p.noise.alpha_auto);
  f(ParamSpec{"outliers.min_part", "--min-part", segment, 0, inf, false, false, "at least 0 (0: keep every point)",
              "Parts of the cloud with fewer points are outliers, left out of the lines (0: keep all)"},
    p.outliers.min_part);
  f(ParamSpec{"outliers.edge_factor", "--outlier-edge-factor", segment, 1, inf, true, false, "above 1",
              "Delaunay edges longer than this many median edges are cut before counting parts"},
    p.outliers.edge_factor);
  f(ParamSpec{"outliers.off_surface_noise", "--outlier-off-noise", segment, 0, inf, false, false, "at least 0",
              "Points farther than this x noise + --outlier-off-spacing x spacing from their neighbours' plane are outliers"},
    p.outliers.off_surface_noise);
  f(ParamSpec{"outliers.off_surface_spacing", "--outlier-off-spacing", segment, 0, inf, false, false, "at least 0",
              "See --outlier-off-noise (edge spacings)"},
    p.outliers.off_surface_spacing);
  f(ParamSpec{"outliers.sparse_factor", "--outlier-sparse-factor", segment, 0, inf, false, false, "at least 0 (0: off)",
              "Points whose second shortest edge is this many times the cloud's median edge are sparse; small sets of them (mixed pixels) are outliers"},
    p.outliers.sparse_factor);
  f(ParamSpec{"outliers.sparse_region", "--outlier-sparse-region", segment, 1, inf, false, false, "at least 1",
              "Connected sparse points fewer than this are outliers; more are a sparsely sampled region, kept"},
    p.outliers.sparse_region);
  f(ParamSpec{"prune.d_max", "--dmax", detect, 1, inf, false, false, "at least 1",
              "Branch depth below which side branches are pruned (step 5)"},
    p.prune.d_max);
  f(ParamSpec{"border.enabled", "--border", detect, 0, 0, false, false, "",
              "Extract the border of open scans and join the sharp lines to it (--no-border: do not)"},
    p.border.enabled);
  f(ParamSpec{"border.angle_deg", "--border-angle", detect, 0, 360, true, true, "between 0 and 360 degrees, exclusive",
              "Largest angular gap (degrees) between a point's projected neighbours above which it is on the border"},
    p.border.angle_deg);
  f(ParamSpec{"border.ring_depth", "--border-ring-depth", detect, 1, 6, false, false, "between 1 and 6 rings",
              "Rings whose points the border gap is measured over"},
    p.border.ring_depth);
  f(ParamSpec{"border.min_points", "--border-min-points", detect, 1, inf, false, false, "at least 1",
              "Connected sets of fewer border points are dropped"},
    p.border.min_points);
  f(ParamSpec{"border.fold_share", "--border-fold-share", detect, 0, 1, false, false, "between 0 and 1",
              "A border vertex is sharp (a knife edge) when more than this share of its neighbourhood folds off its plane (0: off)"},
    p.border.fold_share);
  f(ParamSpec{"border.group_radius", "--border-group-radius", detect, 0, inf, true, false, "positive",
              "Border points within this (mean edges) of a seed form one line vertex"},
    p.border.group_radius);
  f(ParamSpec{"border.max_gap", "--border-max-gap", detect, 0, inf, false, false, "at least 0",
              "Border line ends closer than this (mean edges) are joined"},
    p.border.max_gap);
  f(ParamSpec{"border.clear", "--border-clear", detect, 0, inf, false, false, "at least 0",
              "Sharp line vertices this close (mean edges) to a border point are removed"},
    p.border.clear);
  f(ParamSpec{"border.far", "--border-far", detect, 0, inf, false, false, "at least 0",
              "Sharp line pieces wholly within this (mean edges) of the border are removed"},
    p.border.far);
  f(ParamSpec{"close.n", "--n", detect, 0, inf, false, false, "at least 0 (0: automatic)",
              "Vertices searched around an endpoint when closing (0: automatic)"},
    p.close.n);
  f(ParamSpec{"close.d", "--d", detect, 0, inf, false, false, "at least 0 (0: automatic)",
              "Min path length, in edges, between vertices that get joined (0: automatic)"},
    p.close.d);
  f(ParamSpec{"close.keep_open_lines", "--keep-open-lines", detect, 0, 0, false, false, "",
              "Keep open pieces at least --min-open-length long that the closing would delete (default on)"},
    p.close.keep_open_lines);
  f(ParamSpec{"close.min_open_length", "--min-open-length", detect, 0, inf, false, false, "at least 0",
              "With --keep-open-lines: the shortest open piece kept (mean edges, about 2.2 s each)"},
    p.close.min_open_length);
  f(ParamSpec{"close.closed_only", "--closed-only", detect, 0, 0, false, false, "",
              "Closed lines only, as the paper: every open piece is deleted (overrides --keep-open-lines)"},
    p.close.closed_only);
  f(ParamSpec{"sharp.angle_deg", "--sharp-angle", detect, 0, 90, false, true, "between 0 and 90 degrees (0: no check)",
              "Lines whose two fitted sides meet below this angle (degrees) are dropped (0: keep all)"},
    p.sharp.angle_deg);
  f(ParamSpec{"sharp.min_met_share", "--sharp-met-share", detect, 0, 1, false, false, "between 0 and 1 (0: no check)",
              "Lines along which fewer than this share of vertices sit where two fitted faces meet are dropped"},
    p.sharp.min_met_share);
  f(ParamSpec{"smooth.method", "--smooth", detect, 0, 0, false, false, "none, taubin or snap",
              "Line smoothing: none, taubin, or snap (onto the fitted faces' intersection)"},
    p.smooth.method);
  f(ParamSpec{"smooth.iterations", "--smooth-iterations", detect, 0, inf, false, false, "at least 0",
              "Taubin iterations"},
    p.smooth.iterations);
  f(ParamSpec{"smooth.lambda", "--taubin-lambda", detect, 0, inf, true, true, "positive", "Taubin shrink step"},
    p.smooth.lambda);
  f(ParamSpec{"smooth.mu", "--taubin-mu", detect, -inf, 0, true, true, "negative",
              "Taubin inflate step (|mu| > lambda: no shrinking)"},
    p.smooth.mu);
  f(ParamSpec{"smooth.radius", "--snap-radius", detect, 0, inf, true, false, "positive",
              "Radius of the local plane fits of snap (mean edges)"},
    p.smooth.radius);
  f(ParamSpec{"smooth.max_move", "--snap-max-move", detect, 0, inf, true, false, "positive",
              "A vertex snap would move further (mean edges) is left to Taubin"},
    p.smooth.max_move);
  f(ParamSpec{"smooth.min_angle_deg", "--snap-min-angle", detect, 0, 90, false, true, "between 0 and 90 degrees",
              "Faces closer to parallel than this (degrees) are not snapped onto"},
    p.smooth.min_angle_deg);
  f(ParamSpec{"smooth.min_points", "--snap-min-points", detect, 3, inf, false, false, "at least 3",
              "Points of a face within the radius needed for a plane fit"},
    p.smooth.min_points);
  f(ParamSpec{"smooth.second_ring", "--snap-second-ring", detect, 0, 0, false, false, "",
              "Snap also onto the large clusters beside a vertex's small neighbours"},
    p.smooth.second_ring);
  f(ParamSpec{"smooth.light_iterations", "--snap-light-iterations", detect, 0, inf, false, false, "at least 0",
              "Taubin passes over every line vertex after snapping"},
    p.smooth.light_iterations);
  f(ParamSpec{"localise.enabled", "--localise", detect, 0, 0, false, false, "",
              "Move the line vertices onto the intersection of the faces fitted beside them (--no-localise: do not)"},
    p.localise.enabled);
  f(ParamSpec{"localise.radius", "--localise-radius", detect, 0, inf, true, false, "positive",
              "Radius of the local face fits of the localisation on clean clouds (mean edges)"},
    p.localise.radius);
  f(ParamSpec{"localise.noisy_radius", "--localise-noisy-radius", detect, 0, inf, true, false, "positive",
              "Radius of the local face fits on noisy clouds (mean edges)"},
    p.localise.noisy_radius);
  f(ParamSpec{"localise.exclude", "--localise-exclude", detect, 0, inf, false, false, "at least 0",
              "Face points whose projection lies this close (mean edges) to a crease with another face are left out of its fit"},
    p.localise.exclude);
  f(ParamSpec{"localise.max_move", "--localise-max-move", detect, 0, inf, true, false, "positive",
              "A vertex the localisation would move further (mean edges) stays where it is"},
    p.localise.max_move);
  f(ParamSpec{"localise.max_edge", "--localise-max-edge", detect, 0, inf, false, false, "at least 0",
              "Line edges longer than this (mean edges) are cut into equal pieces before the localisation places them (0: none)"},
    p.localise.max_edge);
  f(ParamSpec{"localise.max_gap", "--localise-max-gap", detect, 0, inf, true, false, "positive",
              "A vertex moves only where both faces come this close (mean edges) to where it would go"},
    p.localise.max_gap);
  f(ParamSpec{"localise.noisy_max_gap", "--localise-noisy-max-gap", detect, 0, inf, true, false, "positive",
              "The same on noisy clouds (mean edges)"},
    p.localise.noisy_max_gap);
  f(ParamSpec{"localise.max_off", "--localise-max-off", detect, 0, inf, true, false, "positive",
              "A line vertex moves only to a place this close (mean edges) to a point of the cloud"},
    p.localise.max_off);
  f(ParamSpec{"localise.noisy_max_off", "--localise-noisy-max-off", detect, 0, inf, true, false, "positive",
              "The same on noisy clouds (mean edges)"},
    p.localise.noisy_max_off);
  f(ParamSpec{"localise.noisy_met_off", "--localise-noisy-met-off", detect, 0, inf, true, false, "positive",
              "On noisy clouds a vertex moved farther than this (mean edges) from the data counts as no meeting"},
    p.localise.noisy_met_off);
  f(ParamSpec{"localise.min_angle_deg", "--localise-min-angle", detect, 0, 90, false, true, "between 0 and 90 degrees",
              "Faces closer to parallel than this (degrees) are not intersected"},
    p.localise.min_angle_deg);
  f(ParamSpec{"localise.min_points", "--localise-min-points", detect, 6, inf, false, false, "at least 6",
              "Points of a face within the radius needed for its fit"},
    p.localise.min_points);
  f(ParamSpec{"localise.curved_f", "--localise-curved-f", detect, 0, inf, false, false, "at least 0",
              "F statistic (quadric against plane) above which a face is fitted as curved"},
    p.localise.curved_f);
  f(ParamSpec{"localise.smooth_iterations", "--localise-smooth-iterations", detect, 0, inf, false, false, "at least 0",
              "Taubin passes moving the vertices the localisation left, the others fixed"},
    p.localise.smooth_iterations);
  f(ParamSpec{"threads", "--threads", segment, 0, inf, false, false, "at least 0 (0: all cores)",
              "Worker threads (0: all cores); results do not depend on it"},
    p.threads);
}

// What giving a parameter implies beyond its value, wherever it is given (the command line,
// the Python module's keywords): alpha given is used as is, noisy cloud or not (noise.alpha_auto
// off), so that --alpha 8 means 8.
inline void imply_given(Params& params, std::string_view key) {
  if (key == "step1.alpha_max_deg") params.noise.alpha_auto = false;
}

// Params from JSON text (`--config`): either an object of parameters in the keys above, nested
// as the report's "parameters" ({"step1": {"k": 20}, "threads": 0}), or a whole report of an
// earlier run, whose "parameters" are taken, so that a report fed back reproduces its run (the
// automatic n and d as they were resolved). Keys left out keep their value in `base`.
// Throws InputError(file, ...) on invalid JSON, an unknown key, a value of the wrong type, or
// a value out of its range.
Params params_from_json(std::string_view text, const std::string& file, Params base = {});

// "none", "taubin", "snap".
const char* to_string(SmoothMethod method);
// The method of that name; false when there is none.
bool smooth_method_from_string(std::string_view name, SmoothMethod& method);

}  // namespace sharplines
