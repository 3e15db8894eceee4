#include "design/sim/csv_columns.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
  if (!line.empty() && trim(line).back() == ',') out.emplace_back();
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  for (const std::string& e : v)
    if (e == x) return true;
  return false;
}

}  // namespace

int CsvColumns::find(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

CsvColumns parse_csv_columns(const std::string& text, const std::string& file,
                             const std::vector<std::string>& required, const std::vector<std::string>& allowed) {
  CsvColumns out;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (!header) {
      for (const std::string& c : cells) {
        if (!contains(allowed, c))
          throw InputError(file, lineno, "header",
                           "unknown column `" + c + "`; the columns are " + joined(allowed) + " (required: " +
                               joined(required) + ")");
        if (contains(out.names, c)) throw InputError(file, lineno, "header", "column `" + c + "` appears twice");
        out.names.push_back(c);
      }
      for (const std::string& r : required)
        if (!contains(out.names, r))
          throw InputError(file, lineno, "header", "missing the column `" + r + "` (required: " + joined(required) + ")");
      out.values.assign(out.names.size(), {});
      out.header_line = lineno;
      header = true;
      continue;
    }
    if (cells.size() != out.names.size())
      throw InputError(file, lineno, "row",
                       "expected " + std::to_string(out.names.size()) + " values (" + joined(out.names) + "), got " +
                           std::to_string(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size())
        throw InputError(file, lineno, out.names[i], "expected a number, got `" + c + "`");
      if (!std::isfinite(v)) throw InputError(file, lineno, out.names[i], "expected a finite number, got `" + c + "`");
      out.values[i].push_back(v);
    }
    out.lines.push_back(lineno);
  }
  if (!header) throw InputError(file, 0, "header", "the file is empty; expected a header such as `" + joined(required) + "`");
  return out;
}

std::string read_csv_file(const std::string& path, const std::string& field) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, field, "is a folder, not a CSV file");
  return read_bounded(path, limits::kMaxCsvBytes, field, "kMaxCsvBytes");
}

}  // namespace rotorforge::sim
