#include "app/stderr_progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace inkflow::app {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// " ETA m:ss" from the time spent on a fraction of the stage; "" too early.
std::string eta(double elapsed, double fraction) {
  if (fraction < 0.02 || fraction >= 1.0 || elapsed < 1.0) return "";
  const long left = std::lround(elapsed * (1.0 - fraction) / fraction);
  char buf[32];
  std::snprintf(buf, sizeof(buf), " ETA %ld:%02ld", left / 60, left % 60);
  return buf;
}

}  // namespace

StderrProgress::StderrProgress() : tty_(isatty(STDERR_FILENO) != 0) {}

StderrProgress::~StderrProgress() {
  if (open_line_) std::fputc('\n', stderr);
}

void StderrProgress::report(std::string_view stage, double fraction) {
  fraction = std::fmin(1.0, std::fmax(0.0, fraction));
  const bool new_stage = stage != last_stage_;
  if (new_stage) {
    if (open_line_) std::fputc('\n', stderr);
    open_line_ = false;
    last_stage_ = std::string(stage);
    last_step_ = -1;
    stage_start_ = now_seconds();
  }
  const std::string left = eta(now_seconds() - stage_start_, fraction);
  if (tty_) {
    const int step = static_cast<int>(fraction * 100.0);
    if (step == last_step_) return;
    last_step_ = step;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.append(width - filled, '-');
    std::fprintf(stderr, "\r%-18.*s [%s] %3d%%%-12s", static_cast<int>(last_stage_.size()),
                 last_stage_.c_str(), bar.c_str(), step, left.c_str());
    open_line_ = step < 100;
    if (step == 100) std::fputc('\n', stderr);
  } else {
    const int step = fraction >= 1.0 ? 2 : (fraction >= 0.5 ? 1 : 0);
    if (step <= last_step_) return;
    last_step_ = step;
    std::fprintf(stderr, "%s: %d%%%s\n", last_stage_.c_str(), step * 50, left.c_str());
  }
  std::fflush(stderr);
}

}  // namespace inkflow::app
