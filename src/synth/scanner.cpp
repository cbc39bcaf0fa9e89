// Sampling options shared by the analytic shapes and the mesh sampler: the scanner stripes, the names.
#include "sharplines/synth.hpp"

#include "sharplines/error.hpp"

#include <cmath>
#include <numbers>

namespace sharplines {

double scanner_acceptance(const Vec3& p, double area_spacing) {
  const double u = p.sum() / std::sqrt(3.0);
  return (2.0 + std::cos(2.0 * std::numbers::pi * u / (kScannerPeriodAreaSpacings * area_spacing))) / 3.0;
}

Sampling sampling_from_name(const std::string& name) {
  if (name == "uniform") return Sampling::uniform;
  if (name == "scanner") return Sampling::scanner;
  throw InputError("", "unknown --sampling '" + name + "' (expected uniform or scanner)");
}

}  // namespace sharplines
