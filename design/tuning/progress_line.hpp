// The progress line of `rotorforge tune` on stderr: evaluations, best cost, elapsed and
// estimated remaining time. On a terminal it is one line rewritten in place ('\r'); when
// stderr is a file or a pipe nothing is printed while it runs (a log should not fill with
// updates), only the final summary.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

#include "design/tuning/tuner.hpp"

namespace rotorforge::tuning {

class ProgressLine {
 public:
  // interactive: rewrite a line in place (stderr is a terminal and not --quiet).
  ProgressLine(std::ostream& out, bool interactive);
  void update(const TuningProgress& p);
  // Ends the in-place line, if one was drawn.
  void finish();

  // The text of one update, without the '\r' (for tests and for the summary).
  static std::string format(const TuningProgress& p);

 private:
  std::ostream& out_;
  bool interactive_;
  bool drawn_ = false;
  std::size_t width_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace rotorforge::tuning
