#include "design/sim/input_replay.hpp"

#include <limits>

#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/sim/csv_columns.hpp"

namespace rotorforge::sim {

std::vector<InputSample> parse_input_csv(const std::string& text, const std::string& file) {
  // The generic reader checks the header (every column once, no other), the row lengths and
  // the numbers; the columns may come in any order.
  const std::vector<std::string> names = {"t", "U1", "U2", "U3", "U4"};
  const CsvColumns csv = parse_csv_columns(text, file, names, names);
  if (csv.rows() == 0) throw InputError(file, 0, "rows", "no input rows after the header");
  int col[5];
  for (int i = 0; i < 5; ++i) col[i] = csv.find(names[static_cast<std::size_t>(i)]);
  std::vector<InputSample> out;
  out.reserve(csv.rows());
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    double v[5];
    for (int i = 0; i < 5; ++i) v[i] = csv.values[static_cast<std::size_t>(col[i])][r];
    const int lineno = csv.lines[r];
    if (!out.empty() && !(v[0] > out.back().t))
      throw InputError(file, lineno, "t", "times must increase strictly (previous row has t = " +
                                              std::to_string(out.back().t) + ")");
    if (out.empty() && v[0] < 0) throw InputError(file, lineno, "t", "the first time must be >= 0");
    out.push_back(InputSample{v[0], {v[1], v[2], v[3], v[4]}});
  }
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
