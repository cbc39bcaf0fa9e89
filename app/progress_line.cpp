#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace sharplines::app {

ProgressLine::ProgressLine(bool quiet) : start_(Clock::now()), last_draw_(start_), stage_start_(start_) {
  enabled_ = !quiet && isatty(STDERR_FILENO) == 1;
  if (const char* after = std::getenv("SHARPLINES_PROGRESS_AFTER")) after_ = std::atof(after);
}

ProgressLine::~ProgressLine() {
  if (drawn_) std::fputs("\r\033[K", stderr);
}

Progress ProgressLine::callback() {
  if (!enabled_) return {};
  return [this](std::string_view stage, std::size_t done, std::size_t total) { update(stage, done, total); };
}

void ProgressLine::update(std::string_view stage, std::size_t done, std::size_t total) {
  const Clock::time_point now = Clock::now();
  if (stage != stage_) {
    stage_ = stage;
    stage_start_ = now;
  }
  if (std::chrono::duration<double>(now - start_).count() < after_) return;
  if (drawn_ && done != total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  const double seconds = std::chrono::duration<double>(now - stage_start_).count();
  const bool points = stage != "graph";  // the graph stages count stages, not points
  if (points && seconds > 0 && done > 0)
    std::fprintf(stderr, "\r\033[Ksharplines: %-14.*s %zu / %zu points, %s", static_cast<int>(stage.size()), stage.data(),
                 done, total, format_rate(static_cast<double>(done) / seconds).c_str());
  else if (total == 0)  // a count without a total: the graph stages done so far
    std::fprintf(stderr, "\r\033[Ksharplines: %-14.*s %zu %s done", static_cast<int>(stage.size()), stage.data(), done,
                 points ? "points" : "stages");
  else
    std::fprintf(stderr, "\r\033[Ksharplines: %-14.*s %zu / %zu%s", static_cast<int>(stage.size()), stage.data(), done,
                 total, points ? " points" : " stages");
  std::fflush(stderr);
}

}  // namespace sharplines::app
