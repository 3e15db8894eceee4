#include "design/common/text_checks.hpp"

namespace rotorforge {

namespace {

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
         c == '+' || c == '-';
}
bool alnum_char(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool control_char(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

// A byte shown in a message: printable as itself, else as \xNN.
std::string shown(const std::string& s) {
  static const char* kHex = "0123456789abcdef";
  std::string o;
  for (std::size_t i = 0; i < s.size() && i < 80; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f || c == '`') {
      o += "\\x";
      o += kHex[c >> 4];
      o += kHex[c & 15];
    } else {
      o += static_cast<char>(c);
    }
  }
  return s.size() > 80 ? o + "..." : o;
}

}  // namespace

std::string name_problem(const std::string& name) {
  if (name.empty()) return "the name is empty";
  if (name.size() > kMaxNameLength)
    return "`" + shown(name) + "` is longer than " + std::to_string(kMaxNameLength) + " characters (kMaxNameLength)";
  for (char c : name)
    if (!name_char(c))
      return "`" + shown(name) + "` has a character outside [A-Za-z0-9_.+-] (names become file names and report text)";
  if (!alnum_char(name[0])) return "`" + shown(name) + "` must start with a letter or a digit";
  if (name.find("..") != std::string::npos) return "`" + shown(name) + "` contains `..`";
  return "";
}

std::string text_problem(const std::string& text) {
  if (text.size() > kMaxDescriptionLength)
    return "longer than " + std::to_string(kMaxDescriptionLength) + " bytes (kMaxDescriptionLength)";
  for (char c : text)
    if (control_char(c))
      return "`" + shown(text) + "` has a control character (a line break, tab, ...); give one line of plain text";
  return "";
}

std::string plain_file_name_problem(const std::string& name) {
  if (name.empty()) return "the file name is empty";
  if (name == "." || name == "..") return "`" + name + "` is not a file name";
  for (char c : name)
    if (c == '/' || c == '\0') return "`" + shown(name) + "` is not a plain file name";
  return "";
}

std::string markdown_text(const std::string& text) {
  static const std::string kSpecial = "\\`*_{}[]<>#!|&~";
  std::string o;
  for (char c : text) {
    if (control_char(c)) {
      o += ' ';
    } else {
      if (kSpecial.find(c) != std::string::npos) o += '\\';
      o += c;
    }
  }
  return o;
}

}  // namespace rotorforge
