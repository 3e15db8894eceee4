#include "codegen/literals.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rotorforge::codegen {

namespace {

// "2" -> "2.0"; "1e-05" and "0.5" are floating literals already.
std::string as_floating(const char* printed) {
  std::string s = printed;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The shortest decimal that reads back as value, for messages ("1e-40", not 17 digits).
std::string shortest(double value) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

void require_finite(double value, const char* what) {
  if (!std::isfinite(value))
    throw std::invalid_argument(std::string("cannot write a non-finite number as a ") + what + " literal");
}

}  // namespace

std::string double_literal(double value) {
  require_finite(value, "double");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return as_floating(buf);
}

std::string float_literal(double value) {
  require_finite(value, "float");
  const float f = static_cast<float>(value);  // round to nearest
  if (!std::isfinite(f)) throw std::invalid_argument("the number " + shortest(value) + " overflows float");
  // A non-zero number that becomes 0 or a subnormal in float (below FLT_MIN = 1.17549435e-38)
  // would change the law silently: a zero thrust coefficient or sample period gives a header
  // that returns the fail-safe command on every input.
  if (value != 0.0 && !std::isnormal(f))
    throw std::invalid_argument("the number " + shortest(value) +
                                " underflows float (below the smallest normal float, 1.17549435e-38)");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
  return as_floating(buf) + "f";
}

std::string scalar_literal(double value, ScalarType type) {
  return type == ScalarType::kFloat ? float_literal(value) : double_literal(value);
}

const char* scalar_name(ScalarType type) noexcept { return type == ScalarType::kFloat ? "float" : "double"; }

}  // namespace rotorforge::codegen
