// C++ floating literals that parse back to the exact value (STYLE.md, "Numbers that
// round-trip"): a double prints with %.17g, a float with %.9g of the float nearest to the
// value and an `f` suffix (17 and 9 significant digits are enough for any binary64 and
// binary32 value). An integral value still prints as a floating literal ("2.0", "2.0f") so
// that no expression of the header is ever integer arithmetic.
#pragma once

#include <string>

namespace rotorforge::codegen {

enum class ScalarType { kDouble, kFloat };

// Throws std::invalid_argument for NaN, infinity, or a double that overflows float or, being
// non-zero, underflows it (becomes 0 or a subnormal).
std::string double_literal(double value);
std::string float_literal(double value);
std::string scalar_literal(double value, ScalarType type);

// The scalar type's C++ name.
const char* scalar_name(ScalarType type) noexcept;

}  // namespace rotorforge::codegen
