// Progress output of a long observer LMI solve (docs/bad-input.md, class 3): a solve that
// runs longer than a few seconds says so on stderr every few seconds, with the solver calls
// done so far, instead of running silently (a large observer takes minutes).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "design/lmi/design_observer.hpp"

namespace rotorforge::cli {

class LmiHeartbeat {
 public:
  // prefix: "lmi" or "design"; states: the observer's state count, shown in the lines.
  LmiHeartbeat(std::string prefix, long states, bool enabled, double first_after_s = 3.0, double every_s = 5.0);
  ~LmiHeartbeat();
  LmiHeartbeat(const LmiHeartbeat&) = delete;
  LmiHeartbeat& operator=(const LmiHeartbeat&) = delete;

  // Options whose on_solve counts the solver calls for the progress lines (valid while
  // this object lives).
  observer::DesignOptions options();

 private:
  std::string prefix_;
  long states_;
  std::atomic<int> calls_{0};
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace rotorforge::cli
