#include "design/sim/trace.hpp"

#include <cstdio>

#include "design/common/errors.hpp"

namespace rotorforge::sim {

const std::vector<std::string>& Trace::base_columns() {
  static const std::vector<std::string> cols = {
      "t",   "phi", "dphi", "theta", "dtheta", "psi", "dpsi", "x",  "dx", "y",  "dy",
      "z",   "dz",  "x_r",  "y_r",   "z_r",    "psi_r", "U1", "U2", "U3", "U4",
      "rotor_speed_squared_requested_1", "rotor_speed_squared_requested_2", "rotor_speed_squared_requested_3",
      "rotor_speed_squared_requested_4", "rotor_speed_squared_1", "rotor_speed_squared_2", "rotor_speed_squared_3",
      "rotor_speed_squared_4"};
  return cols;
}

Trace::Trace(std::vector<std::string> extra_columns) : columns_(base_columns()) {
  columns_.insert(columns_.end(), extra_columns.begin(), extra_columns.end());
}

int Trace::column(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

void Trace::append(const double* values) {
  ++rows_;
  if (sink_) write_row(sink_.get(), values);
  else data_.insert(data_.end(), values, values + width());
}

void Trace::write_row(std::FILE* f, const double* values) const {
  for (std::size_t c = 0; c < width(); ++c) std::fprintf(f, c ? ",%.17g" : "%.17g", values[c]);
  std::fputc('\n', f);
}

std::string Trace::to_csv() const {
  std::string out;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) out += ',';
    out += columns_[i];
  }
  out += '\n';
  char buf[32];
  const std::size_t held = width() ? data_.size() / width() : 0;
  for (std::size_t r = 0; r < held; ++r) {
    for (std::size_t c = 0; c < width(); ++c) {
      if (c) out += ',';
      std::snprintf(buf, sizeof buf, "%.17g", at(r, c));
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void Trace::stream_to(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wbx");  // x: never through an existing file or link
  if (!f) throw InputError(path, 0, "-o", "cannot open the trace for writing");
  sink_.reset(f, [](std::FILE* p) { std::fclose(p); });
  sink_path_ = path;
  for (std::size_t i = 0; i < columns_.size(); ++i) std::fprintf(f, i ? ",%s" : "%s", columns_[i].c_str());
  std::fputc('\n', f);
  // Rows recorded before go out first.
  const std::size_t held = width() ? data_.size() / width() : 0;
  for (std::size_t r = 0; r < held; ++r) write_row(f, &data_[r * width()]);
  data_.clear();
  data_.shrink_to_fit();
}

void Trace::close_stream() {
  if (!sink_) return;
  std::FILE* f = sink_.get();
  const bool ok = std::ferror(f) == 0 && std::fflush(f) == 0;
  sink_.reset();
  if (!ok) throw InputError(sink_path_, 0, "-o", "writing the trace failed (disk full?)");
}

}  // namespace rotorforge::sim
