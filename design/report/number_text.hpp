// A number as report text: printf-formatted, and never "nan" or "inf" in a table (a quantity
// that was not measured says so).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace rotorforge::report {

inline std::string number_text(double v, const char* format = "%.4g", const char* not_finite = "not measured") {
  if (!std::isfinite(v)) return not_finite;
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace rotorforge::report
