// Scanner sampling's stripes, shared by the analytic shapes and the mesh sampler.
#include "sharplines/synth.hpp"

#include <cmath>
#include <numbers>

namespace sharplines {

double scanner_acceptance(const Vec3& p, double spacing) {
  const double u = p.sum() / std::sqrt(3.0);
  return (2.0 + std::cos(2.0 * std::numbers::pi * u / (kScannerPeriodSpacings * spacing))) / 3.0;
}

}  // namespace sharplines
