#include "sharplines/params.hpp"

#include "sharplines/error.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace sharplines {

namespace {

template <class T>
[[noreturn]] void invalid(const char* option, const char* rule, T got) {
  std::ostringstream s;
  s << option << " must be " << rule << " (got " << got << ")";
  throw InputError("", s.str());
}

}  // namespace

void Params::validate() const {
  if (k < 3) invalid("--k", "at least 3", k);
  if (!(alpha_max_deg > 0.0 && alpha_max_deg < 90.0)) invalid("--alpha", "between 0 and 90 degrees, exclusive", alpha_max_deg);
  if (!std::isfinite(noise_threshold)) invalid("--noise-threshold", "a number (negative: never filter)", noise_threshold);
  if (normal_support < 1 || normal_support > 5) invalid("--normal-support", "between 1 and 5 rings", normal_support);
  if (normal_iterations < 0 || normal_iterations > 1000) invalid("--normal-iterations", "between 0 and 1000", normal_iterations);
  if (normal_shift < -1 || normal_shift > 5) invalid("--normal-shift", "between 0 and 5 rings (-1: automatic)", normal_shift);
  if (min_part < 0) invalid("--min-part", "at least 0 (0: keep every point)", min_part);
  if (d_max < 1) invalid("--dmax", "at least 1", d_max);
  if (n < 0) invalid("--n", "at least 0 (0: automatic)", n);
  if (d < 0) invalid("--d", "at least 0 (0: automatic)", d);
  if (smooth != SmoothMethod::none && smooth != SmoothMethod::taubin && smooth != SmoothMethod::snap)
    invalid("--smooth", "none, taubin or snap", static_cast<int>(smooth));
  if (smooth_iterations < 0) invalid("--smooth-iterations", "at least 0", smooth_iterations);
  if (!std::isfinite(taubin_lambda) || !(taubin_lambda > 0.0)) invalid("--taubin-lambda", "positive", taubin_lambda);
  if (!std::isfinite(taubin_mu) || !(taubin_mu < 0.0)) invalid("--taubin-mu", "negative", taubin_mu);
  if (!(border_angle_deg > 0.0 && border_angle_deg < 360.0))
    invalid("--border-angle", "between 0 and 360 degrees, exclusive", border_angle_deg);
  if (threads < 0) invalid("--threads", "at least 0 (0: all cores)", threads);
}

}  // namespace sharplines
