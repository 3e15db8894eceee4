#include "design/tuning/progress_line.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::tuning {

namespace {

std::string duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  return buf;
}

}  // namespace

ProgressLine::ProgressLine(std::ostream& out, bool interactive) : out_(out), interactive_(interactive) {}

std::string ProgressLine::format(const TuningProgress& p) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "tune [%s] %ld/%ld evaluations, best cost %.6g, elapsed %s, about %s left",
                p.stage.c_str(), p.evaluations, p.budget, p.best_cost, duration(p.elapsed_s).c_str(),
                duration(p.remaining_s).c_str());
  return buf;
}

void ProgressLine::update(const TuningProgress& p) {
  if (!interactive_) return;
  // At most ten redraws a second: a terminal is slow next to a short simulation.
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  std::string line = format(p);
  const std::size_t len = line.size();
  if (len < width_) line.append(width_ - len, ' ');  // blank out the longer previous line
  width_ = len;
  out_ << '\r' << line << std::flush;
  drawn_ = true;
}

void ProgressLine::finish() {
  if (drawn_) out_ << '\n' << std::flush;
  drawn_ = false;
}

}  // namespace rotorforge::tuning
