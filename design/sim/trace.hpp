// The recorded time series of a run; written as trace.csv with the columns of
// ARCHITECTURE.md first (t, the 12 states, x_r, y_r, z_r, psi_r, U1..U4), then extras.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::sim {

class Trace {
 public:
  static const std::vector<std::string>& base_columns();
  explicit Trace(std::vector<std::string> extra_columns = {});
  const std::vector<std::string>& columns() const noexcept { return columns_; }
  std::size_t width() const noexcept { return columns_.size(); }
  std::size_t rows() const noexcept { return width() ? data_.size() / width() : 0; }
  // Appends a row; values must have width() entries.
  void append(const double* values) { data_.insert(data_.end(), values, values + width()); }
  double at(std::size_t row, std::size_t col) const noexcept { return data_[row * width() + col]; }
  // Column index by name, or -1.
  int column(const std::string& name) const noexcept;
  void reserve(std::size_t rows) { data_.reserve(rows * width()); }
  // CSV with 17 significant digits (round-trips).
  std::string to_csv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
};

}  // namespace rotorforge::sim
