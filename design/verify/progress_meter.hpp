// The progress of a campaign on stderr: draws done, rate and estimated time left. On a
// terminal it is one line rewritten in place at most five times a second; otherwise (a log,
// a pipe, a batch job) only the closing line is printed.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace rotorforge::verify {

class ProgressMeter {
 public:
  // scale: how many draws in all one local draw stands for (the ranks of an MPI run, which
  // progress at about the same pace), for the rate and the estimate.
  ProgressMeter(std::ostream& out, bool interactive, long total, double scale = 1.0);
  void update(long done);
  // Ends the line and prints the closing summary (unless quiet).
  void finish(long done, bool quiet);

  static std::string format(long done, long total, double seconds);

 private:
  std::ostream& out_;
  bool interactive_;
  long total_;
  double scale_;
  std::chrono::steady_clock::time_point start_, last_{};
  std::size_t width_ = 0;
  bool drawn_ = false;
};

}  // namespace rotorforge::verify
