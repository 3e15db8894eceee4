#include "codegen/names.hpp"

#include <algorithm>
#include <iterator>

namespace rotorforge::codegen {

namespace {

// C++20 keywords and alternative tokens ([lex.key], [lex.digraph]); a namespace named like
// any of them would not compile in some standard the header may be compiled with.
const char* const kKeywords[] = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
    "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
    "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
    "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
    "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
    "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
    "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
    "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
    "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
    "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
    // Names the header itself uses at namespace scope, which a namespace would shadow.
    "std", "detail", "rotorforge"};

// Names that the standard headers the generated header includes (<cmath>, <cstdint>,
// <cstddef>, <limits>, and the C headers behind them) define as macros or declare at global
// scope, and the names the compilers predefine as macros in GNU modes (`linux`, `unix`
// under -std=gnu++14). A namespace with such a name does not compile, or compiles to
// something else (a macro expands), in some user's build.
const char* const kLibraryNames[] = {
    // macros of <cstddef>, <cstdint>, <climits>, <cfloat>, <cerrno>, <cassert>, <cmath>
    "NULL", "offsetof", "errno", "assert", "EOF", "INFINITY", "NAN", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL",
    "FP_NAN", "FP_INFINITE", "FP_ZERO", "FP_SUBNORMAL", "FP_NORMAL", "FP_FAST_FMA", "FP_ILOGB0", "FP_ILOGBNAN",
    "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling", "M_E", "M_LOG2E", "M_LOG10E", "M_LN2", "M_LN10", "M_PI",
    "M_PI_2", "M_PI_4", "M_1_PI", "M_2_PI", "M_2_SQRTPI", "M_SQRT2", "M_SQRT1_2", "CHAR_BIT", "INT_MAX", "INT_MIN",
    "UINT_MAX", "LONG_MAX", "LONG_MIN", "SIZE_MAX", "INT8_MAX", "INT16_MAX", "INT32_MAX", "INT64_MAX", "UINT8_MAX",
    "UINT16_MAX", "UINT32_MAX", "UINT64_MAX", "INTMAX_MAX", "UINTMAX_MAX", "PTRDIFF_MAX", "FLT_MAX", "FLT_MIN",
    "FLT_EPSILON", "DBL_MAX", "DBL_MIN", "DBL_EPSILON", "EDOM", "ERANGE", "EILSEQ",
    // predefined platform macros of GCC and Clang in GNU modes
    "linux", "unix", "i386", "i686", "x86_64", "arm", "mips", "sparc", "vax", "sun", "BSD",
    // types and functions at global scope
    "size_t", "ptrdiff_t", "max_align_t", "nullptr_t", "int8_t", "int16_t", "int32_t", "int64_t", "uint8_t",
    "uint16_t", "uint32_t", "uint64_t", "intptr_t", "uintptr_t", "intmax_t", "uintmax_t", "int_least8_t",
    "int_fast8_t", "float_t", "double_t", "div_t", "ldiv_t", "main", "abs", "labs", "div", "exit", "abort",
    "malloc", "free", "memcpy", "memset", "printf", "signal", "raise", "time", "clock",
    "acos", "asin", "atan", "atan2", "cos", "sin", "tan", "cosh", "sinh", "tanh", "acosh", "asinh", "atanh", "exp",
    "exp2", "expm1", "frexp", "ldexp", "log", "log10", "log1p", "log2", "logb", "ilogb", "modf", "scalbn",
    "scalbln", "cbrt", "fabs", "hypot", "pow", "sqrt", "erf", "erfc", "lgamma", "tgamma", "ceil", "floor",
    "nearbyint", "rint", "lrint", "llrint", "round", "lround", "llround", "trunc", "fmod", "remainder", "remquo",
    "copysign", "nan", "nextafter", "nexttoward", "fdim", "fmax", "fmin", "fma", "fpclassify", "isfinite",
    "isinf", "isnan", "isnormal", "signbit", "isgreater", "isless", "isunordered", "gamma", "j0", "j1", "y0", "y1",
    "jn", "yn", "drem", "finite", "significand"};

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string namespace_problem(const std::string& name) {
  if (name.empty()) return "the namespace is empty";
  if (!is_alpha(name[0])) return "`" + name + "` is not a C++ identifier (it must start with a letter or '_')";
  for (char c : name)
    if (!is_alpha(c) && !is_digit(c))
      return "`" + name + "` is not a C++ identifier (only letters, digits and '_' are allowed)";
  if (std::find_if(std::begin(kKeywords), std::end(kKeywords), [&](const char* k) { return name == k; }) !=
      std::end(kKeywords))
    return "`" + name + "` is a C++ keyword or a name the header uses itself";
  if (std::find_if(std::begin(kLibraryNames), std::end(kLibraryNames), [&](const char* k) { return name == k; }) !=
      std::end(kLibraryNames))
    return "`" + name + "` is a macro or global name of the standard library or the compiler (<cmath>, <cstdint>, "
           "<cstddef>, predefined macros); the header would not compile with it as the namespace";
  if (name[0] == '_' || name.find("__") != std::string::npos)
    return "`" + name + "` is reserved to the C++ implementation (leading '_' or a double '_')";
  return "";
}

std::string header_name_problem(const std::string& name) {
  if (name.empty()) return "the header name is empty";
  if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    return "`" + name + "` has a path separator; give a plain file name, it is written inside -o DIR";
  if (name.find("..") != std::string::npos) return "`" + name + "` contains `..`";
  if (name[0] == '.') return "`" + name + "` starts with '.'";
  for (char c : name)
    if (!is_alpha(c) && !is_digit(c) && c != '.' && c != '-' && c != '+')
      return "`" + name + "` has a character outside [A-Za-z0-9_.+-]";
  if (!ends_with(name, ".hpp") && !ends_with(name, ".h")) return "`" + name + "` must end in .hpp or .h";
  if (name == ".hpp" || name == ".h") return "`" + name + "` has no name before the extension";
  return "";
}

std::string scalar_problem(const std::string& scalar) {
  if (scalar == "double" || scalar == "float") return "";
  return "`" + scalar + "` is not a scalar type of the header; expected double or float";
}

}  // namespace rotorforge::codegen
