// The recorded time series of a run; written as trace.csv with the columns of
// ARCHITECTURE.md first (t, the 12 states, x_r, y_r, z_r, psi_r, U1..U4), then extras.
// A trace is either held in memory (tests, the tuner's callers) or streamed: stream_to()
// writes every row to a file as it is recorded and keeps none, so a long run's trace costs
// no memory (a 1e7-step run held 648 MB in memory before).
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace rotorforge::sim {

class Trace {
 public:
  static const std::vector<std::string>& base_columns();
  explicit Trace(std::vector<std::string> extra_columns = {});
  const std::vector<std::string>& columns() const noexcept { return columns_; }
  std::size_t width() const noexcept { return columns_.size(); }
  // Rows recorded (held or streamed).
  std::size_t rows() const noexcept { return rows_; }
  // Appends a row; values must have width() entries.
  void append(const double* values);
  // Row values of a trace held in memory (not of a streamed one).
  double at(std::size_t row, std::size_t col) const noexcept { return data_[row * width() + col]; }
  // Column index by name, or -1.
  int column(const std::string& name) const noexcept;
  void reserve(std::size_t rows) {
    if (!sink_) data_.reserve(rows * width());
  }
  // CSV with 17 significant digits (round-trips), of a trace held in memory.
  std::string to_csv() const;

  // From now on, rows go to `path` (the header first) as CSV, byte for byte what to_csv()
  // gives, and are not held. Throws InputError(path, -o) when the file cannot be written.
  void stream_to(const std::string& path);
  bool streamed() const noexcept { return static_cast<bool>(sink_); }
  // Flushes and closes a streamed trace; throws InputError when a write failed (disk full).
  void close_stream();

 private:
  void write_row(std::FILE* f, const double* values) const;

  std::vector<std::string> columns_;
  std::vector<double> data_;
  std::size_t rows_ = 0;
  std::shared_ptr<std::FILE> sink_;
  std::string sink_path_;
};

}  // namespace rotorforge::sim
