// The per-point view of step 1 that `segment` and `detect --labels` write.
#pragma once

#include "sharplines/io.hpp"
#include "sharplines/pipeline.hpp"

namespace sharplines::app {

// cluster id, small flag, normal, and a colour per cluster: large clusters in distinct
// bright hues (golden-ratio steps, so neighbouring ids differ), small ones dark grey; and
// the border flag when labels.border holds one per point (detect with border detection on).
PointAttributes segmentation_attributes(const PointLabels& labels);

}  // namespace sharplines::app
