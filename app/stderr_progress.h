// The command line's progress display (libraries only report progress).
#pragma once

#include <string>
#include <string_view>

#include "core/progress.h"

namespace inkflow::app {

/// Draws a bar on stderr when it is a terminal, else a line per stage at 0%,
/// 50% and 100%; once a stage is a few percent along, both show its
/// estimated time left ("ETA 1:23").
class StderrProgress final : public ProgressSink {
 public:
  StderrProgress();
  ~StderrProgress() override;
  void report(std::string_view stage, double fraction) override;

 private:
  bool tty_ = false;
  std::string last_stage_;
  int last_step_ = -1;
  bool open_line_ = false;
  double stage_start_ = 0;  ///< seconds (steady clock) when the stage began
};

}  // namespace inkflow::app
