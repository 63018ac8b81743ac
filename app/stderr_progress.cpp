#include "app/stderr_progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace inkflow::app {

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
  }
  if (tty_) {
    const int step = static_cast<int>(fraction * 100.0);
    if (step == last_step_) return;
    last_step_ = step;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.append(width - filled, '-');
    std::fprintf(stderr, "\r%-18.*s [%s] %3d%%", static_cast<int>(last_stage_.size()),
                 last_stage_.c_str(), bar.c_str(), step);
    open_line_ = step < 100;
    if (step == 100) std::fputc('\n', stderr);
  } else {
    const int step = fraction >= 1.0 ? 2 : (fraction >= 0.5 ? 1 : 0);
    if (step <= last_step_) return;
    last_step_ = step;
    std::fprintf(stderr, "%s: %d%%\n", last_stage_.c_str(), step * 50);
  }
  std::fflush(stderr);
}

}  // namespace inkflow::app
