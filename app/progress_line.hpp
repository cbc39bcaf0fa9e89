// A progress line on stderr while detect or segment runs: only when stderr is a terminal,
// only once the run has taken about a second (SHARPLINES_PROGRESS_AFTER seconds, for tests),
// never with --quiet. One line, redrawn in place at most ten times a second, cleared at the end.
#pragma once

#include "sharplines/progress.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace sharplines::app {

// A rate with three significant figures at any size: "0.50 points/s", "950 points/s",
// "12.3k points/s", "4.56M points/s" (a large --k runs at a few hundred points a second,
// which "%.0fk" printed as "0k").
inline std::string format_rate(double per_second) {
  const char* unit = "";
  if (per_second >= 1e6) {
    per_second /= 1e6;
    unit = "M";
  } else if (per_second >= 1e3) {
    per_second /= 1e3;
    unit = "k";
  }
  char buf[48];
  const char* format = per_second >= 100 ? "%.0f%s points/s" : per_second >= 10 ? "%.1f%s points/s" : "%.2f%s points/s";
  std::snprintf(buf, sizeof buf, format, per_second, unit);
  return buf;
}

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  ~ProgressLine();  // clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // The callback for the library (empty when no line is drawn).
  Progress callback();

 private:
  void update(std::string_view stage, std::size_t done, std::size_t total);

  using Clock = std::chrono::steady_clock;
  bool enabled_ = false;
  double after_ = 1.0;
  Clock::time_point start_, last_draw_, stage_start_;
  std::string stage_;
  bool drawn_ = false;
};

}  // namespace sharplines::app
