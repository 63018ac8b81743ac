// Progress reporting from long library work. Libraries report; the app draws
// (app/stderr_progress.h).
#pragma once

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

}  // namespace inkflow
