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
