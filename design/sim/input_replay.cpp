#include "design/sim/input_replay.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"

namespace rotorforge::sim {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<InputSample> parse_input_csv(const std::string& text, const std::string& file) {
  static const char* kNames[5] = {"t", "U1", "U2", "U3", "U4"};
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  std::vector<InputSample> out;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (!header) {
      if (cells.size() != 5)
        throw InputError(file, lineno, "header", "expected the header `t,U1,U2,U3,U4`, got " +
                                                     std::to_string(cells.size()) + " columns");
      for (int i = 0; i < 5; ++i)
        if (cells[i] != kNames[i])
          throw InputError(file, lineno, "header", std::string("column ") + std::to_string(i + 1) +
                                                       " must be `" + kNames[i] + "`, got `" + cells[i] + "`");
      header = true;
      continue;
    }
    if (cells.size() != 5)
      throw InputError(file, lineno, "row", "expected 5 values (t,U1,U2,U3,U4), got " +
                                                std::to_string(cells.size()));
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const std::string& c = cells[i];
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size())
        throw InputError(file, lineno, kNames[i], "expected a number, got `" + c + "`");
      if (!std::isfinite(v[i]))
        throw InputError(file, lineno, kNames[i], "expected a finite number, got `" + c + "`");
    }
    if (!out.empty() && !(v[0] > out.back().t))
      throw InputError(file, lineno, "t", "times must increase strictly (previous row has t = " +
                                              std::to_string(out.back().t) + ")");
    if (out.empty() && v[0] < 0) throw InputError(file, lineno, "t", "the first time must be >= 0");
    out.push_back(InputSample{v[0], {v[1], v[2], v[3], v[4]}});
  }
  if (!header) throw InputError(file, 0, "header", "the file is empty; expected `t,U1,U2,U3,U4`");
  if (out.empty()) throw InputError(file, 0, "rows", "no input rows after the header");
  return out;
}

std::vector<InputSample> load_input_csv(const std::string& path) {
  return parse_input_csv(read_bounded(path, limits::kMaxCsvBytes, "--inputs", "kMaxCsvBytes"), path);
}

InputReplay::InputReplay(std::vector<InputSample> samples, const VehicleParams<double>& nominal,
                         double control_period)
    : samples_(std::move(samples)),
      mixer_(nominal, std::numeric_limits<double>::infinity()),
      period_(control_period) {}

Command<double> InputReplay::update(const double (&)[12], const Reference<double>&) noexcept {
  const double t = step_ * period_;
  ++step_;
  // ZOH: the last row at or before t (before the first row, the first row's values).
  while (index_ + 1 < samples_.size() && samples_[index_ + 1].t <= t + 1e-12) ++index_;
  Command<double> c{};
  for (int i = 0; i < 4; ++i) c.u[i] = samples_[index_].u[i];
  double requested[4];
  if (mixer_.to_rotor_speeds_squared(c.u, requested, c.rotor_speed_squared)) c.status |= kStatusRotorSaturated;
  return c;
}

}  // namespace rotorforge::sim
