// A progress line on stderr while detect or segment runs: only when stderr is a terminal,
// only once the run has taken about a second (SHARPLINES_PROGRESS_AFTER seconds, for tests),
// never with --quiet. One line, redrawn in place at most ten times a second, cleared at the end.
#pragma once

#include "sharplines/progress.hpp"

#include <chrono>
#include <string>

namespace sharplines::app {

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
