#pragma once
/// Showing a batch's progress: a bar redrawn in place on a terminal (count, rate, ETA, not graded so far),
/// one plain line per finished submission otherwise (a log, CI).

#include <chrono>
#include <ostream>

#include "grader/batch/class_grading.h"

namespace grader::app {

class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}
  void update(const batch::ClassProgress& progress);
  /// Ends the bar's line on a terminal.
  void finish();

 private:
  std::ostream& out_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace grader::app
