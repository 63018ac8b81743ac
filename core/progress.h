// Progress reporting from long library work. Libraries report; the app draws.
#pragma once

#include <string>
#include <string_view>

namespace inkflow {

/// Receives progress of long operations. fraction in [0, 1] within the named stage.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void report(std::string_view stage, double fraction) = 0;
};

/// Reports nothing.
class NullProgress final : public ProgressSink {
 public:
  void report(std::string_view, double) override {}
};

/// Draws a bar on stderr when it is a terminal, else a line per stage at 0%,
/// 50% and 100%.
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
};

}  // namespace inkflow
