// Units here: "spacing" is measure.hpp's edge spacing (about 2.2 s) for the thresholds, and
// sqrt(area / points) (about 2 s) for the generated parts' noise levels quoted, as measured
// before the project took s (spacing.hpp) as its one unit; the README restates them in s.
//
// Step 1 on noisy clouds. The method as published assumes clean points: with Gaussian noise
// of 0.3 spacing along the normal, adjacent 1-ring normals differ by a median 18 degrees
// and the 8-degree region growing shatters every face (docs/QUALITY.md, first table of the
// issue). This stage measures the cloud (measure.hpp) and, when its noise is above
// params.noise.threshold spacings, replaces step 1's normals by wider, filtered ones
// (denoise.hpp), derives the growth threshold from the normal noise that remains, and grows
// the regions again. Clean clouds (noise at or below the threshold) are left exactly as
// step 1 made them.
//
// The rule (measured on the generated parts at noise 0.1 to 1.0 spacing; the alternatives
// tried are in the README):
//   normals:   plane fit to the 2-ring (noise below params.noise.light_below, 0.16 spacing)
//              or 3-ring (above); each point then takes, among the fits of its 1-ring
//              (noise below 0.2 spacing) or 2-ring (above), the one of least surface
//              variation whose plane passes within 1 (0.5) sigma of it, so that points near
//              a crease take a fit wholly on their own face; then 5 (below light_below) or 20
//              bilateral passes with an angular width equal to the median angle between
//              adjacent fitted normals; a 2-ring fit whose normals come out a median 6
//              degrees apart or more (a thin wall) is redone as the full recipe;
//   alpha:     clamp(6 x the median adjacent angle after filtering, 5, params.step1.alpha_max_deg)
//              degrees, or params.step1.alpha_max_deg when !params.noise.alpha_auto.
#pragma once

#include "sharplines/measure.hpp"
#include "sharplines/pipeline.hpp"

namespace sharplines {

// Step 1's products as the lines use them, and what the stage measured.
struct NoiseAdapted {
  Step1Result step1;        // normals, variation and clustering replaced when the cloud is noisy
  Report::Measure measure;  // the cloud as measured, and what was done about it
};

// Inputs:  points    working points (P); step1: step 1's products over them (moved in)
//          measured  measure_cloud of these points (or of the cloud they were taken from:
//                    the pipeline measures once, before leaving outliers out)
//          params    params.noise, params.step1.alpha_max_deg, params.threads
// Output:  step1 as it came in on clean clouds; refitted, filtered and regrown on noisy ones
NoiseAdapted adapt_step1_to_noise(const WorkingPoints& points, Step1Result step1, const CloudMeasure& measured,
                                  const Params& params);

}  // namespace sharplines
