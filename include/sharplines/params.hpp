// All parameters of the method, with the paper's names and defaults (ALGORITHM.md).
#pragma once

namespace sharplines {

enum class SmoothMethod { none, taubin, snap };

struct Params {
  // Step 1.
  int k = 20;                   // nearest neighbours the Delaunay 1-ring is built from (paper: 20)
  double alpha_max_deg = 8.0;   // max angle between normals of adjacent points of a cluster (paper: 8)
  // Noisy clouds (noise.hpp): when the estimated noise is above noise_threshold x the edge
  // spacing (measure.hpp's median Delaunay edge less noise, about 2.2 s: 0.05 is about 0.11 s),
  // normals are refitted to the normal_support-ring, filtered by normal_iterations bilateral
  // passes, and (alpha_auto) alpha is derived from the normal noise left, at most alpha_max_deg.
  double noise_threshold = 0.05;  // negative: never (the paper's step 1 on every cloud)
  int normal_support = 3;
  int normal_iterations = 20;
  int normal_shift = -1;          // rings searched for a shifted fit (-1: 1 below a noise of 0.2 edge spacing, about 0.44 s; 2 above)
  bool alpha_auto = true;         // false: alpha_max_deg exactly, noisy or not (--alpha sets it)
  // Before step 2: parts of the cloud with fewer points (connected by Delaunay edges of at
  // most 8 median edge lengths) are outliers and left out (outliers.hpp). 0: keep all.
  int min_part = 20;
  // Step 5.
  int d_max = 5;                // branch depth, in edges, below which a side branch is pruned (paper: 5)
  // Step 6. 0 means automatic (derived from the graph; see close.hpp for the rule).
  int n = 0;                    // vertices searched around an endpoint when closing
  int d = 0;                    // min path length, in edges, between two vertices that get joined
  // Step 7.
  // snap: Chamfer distance to the true edges 0.14-0.26 s on the clean generated parts (uniform
  // sampling), against 0.74-0.93 s with taubin (docs/QUALITY.md), and never worse under noise.
  SmoothMethod smooth = SmoothMethod::snap;
  int smooth_iterations = 20;   // Taubin passes (ALGORITHM.md reference: 20)
  double taubin_lambda = 0.5;   // Taubin shrink step
  double taubin_mu = -0.53;     // Taubin inflate step (|mu| > lambda: no shrinking)
  // Open clouds.
  bool border = true;           // extract the border of open scans and join it to the lines
  double border_angle_deg = 90; // angular gap in the ring above which a point is on the border
  // Execution.
  int threads = 0;              // 0: all cores; every stage. Results do not depend on it.

  // Throws InputError (with an empty file name) naming the first invalid parameter.
  void validate() const;
};

}  // namespace sharplines
