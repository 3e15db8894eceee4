#include "design/verify/progress_meter.hpp"

#include <algorithm>
#include <cstdio>

namespace rotorforge::verify {

ProgressMeter::ProgressMeter(std::ostream& out, bool interactive, long total, double scale)
    : out_(out), interactive_(interactive), total_(total), scale_(scale), start_(std::chrono::steady_clock::now()) {}

std::string ProgressMeter::format(long done, long total, double seconds) {
  char buf[160];
  const double rate = seconds > 0 ? done / seconds : 0.0;
  const double pct = total > 0 ? 100.0 * done / total : 100.0;
  if (done < total && rate > 0) {
    std::snprintf(buf, sizeof buf, "verify: %ld/%ld draws (%.0f %%), %.1f draws/s, ETA %.0f s", done, total, pct, rate,
                  (total - done) / rate);
  } else {
    std::snprintf(buf, sizeof buf, "verify: %ld/%ld draws (%.0f %%), %.1f draws/s, %.1f s", done, total, pct, rate, seconds);
  }
  return buf;
}

void ProgressMeter::update(long done) {
  if (!interactive_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(200) && done < total_) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  const long shown = std::min(total_, static_cast<long>(done * scale_));
  std::string line = format(shown, total_, s);
  const std::size_t w = line.size();
  if (line.size() < width_) line.append(width_ - line.size(), ' ');
  width_ = w;
  out_ << '\r' << line << std::flush;
  drawn_ = true;
}

void ProgressMeter::finish(long done, bool quiet) {
  if (drawn_) out_ << "\r" << std::string(width_, ' ') << "\r";
  if (!quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    out_ << format(std::min(total_, static_cast<long>(done * scale_)), total_, s) << "\n";
  }
  out_ << std::flush;
  drawn_ = false;
}

}  // namespace rotorforge::verify
