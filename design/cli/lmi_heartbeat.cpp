#include "design/cli/lmi_heartbeat.hpp"

#include <cstdio>
#include <iostream>

namespace rotorforge::cli {

LmiHeartbeat::LmiHeartbeat(std::string prefix, long states, bool enabled, double first_after_s, double every_s)
    : prefix_(std::move(prefix)), states_(states) {
  if (!enabled) return;
  thread_ = std::thread([this, first_after_s, every_s]() {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(m_);
    auto wait = std::chrono::duration<double>(first_after_s);
    while (!cv_.wait_for(lock, wait, [this] { return stop_; })) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s: still solving the observer LMI (%ld states): %.0f s, %d solver calls so far\n",
                    prefix_.c_str(), states_, s, calls_.load());
      std::cerr << buf << std::flush;
      wait = std::chrono::duration<double>(every_s);
    }
  });
}

LmiHeartbeat::~LmiHeartbeat() {
  {
    std::lock_guard<std::mutex> g(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

observer::DesignOptions LmiHeartbeat::options() {
  observer::DesignOptions o;
  o.on_solve = [this](int n, double) { calls_.store(n); };
  return o;
}

}  // namespace rotorforge::cli
