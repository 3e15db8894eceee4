#include "codegen/amalgamate.hpp"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

namespace rotorforge::codegen {

namespace {

const std::set<std::string> kAllowedStdHeaders = {"cmath", "cstdint", "cstddef", "limits"};

struct ParsedHeader {
  std::vector<std::string> preamble;  // leading comment lines
  std::vector<std::string> body;      // between the guard lines, includes removed
  std::vector<std::string> runtime_includes;
  std::vector<std::string> std_includes;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& what) {
  throw AmalgamationError(file + ":" + std::to_string(line + 1) + ": " + what);
}

ParsedHeader parse(const std::string& name, const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);

  static const std::regex ifndef(R"(#\s*ifndef\s+([A-Za-z_][A-Za-z0-9_]*)\s*)");
  static const std::regex define(R"(#\s*define\s+([A-Za-z_][A-Za-z0-9_]*)\s*)");
  static const std::regex endif(R"(#\s*endif\s*(//.*)?)");
  static const std::regex std_include(R"(#\s*include\s*<([^>]+)>\s*(//.*)?)");
  static const std::regex quoted_include(R"re(#\s*include\s*"([^"]+)"\s*(//.*)?)re");
  static const std::regex any_include(R"(#\s*include\b.*)");

  ParsedHeader h;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    if (t.empty() || t.rfind("//", 0) == 0) {
      h.preamble.push_back(lines[i]);
      continue;
    }
    break;
  }
  std::smatch m;
  if (i == lines.size()) fail(name, i, "no include guard (expected #ifndef NAME after the leading comments)");
  std::string first = trim(lines[i]);
  if (!std::regex_match(first, m, ifndef))
    fail(name, i, "expected the include guard `#ifndef NAME` as the first line after the leading comments, got `" +
                      first + "`");
  const std::string guard = m[1];
  std::size_t j = i + 1;
  while (j < lines.size() && trim(lines[j]).empty()) ++j;
  std::string second = j < lines.size() ? trim(lines[j]) : "";
  if (!std::regex_match(second, m, define) || m[1] != guard)
    fail(name, j, "expected `#define " + guard + "` right after `#ifndef " + guard + "`");
  std::size_t last = lines.size();
  while (last > j + 1 && trim(lines[last - 1]).empty()) --last;
  if (last <= j + 1 || !std::regex_match(trim(lines[last - 1]), endif))
    fail(name, last ? last - 1 : 0, "expected the closing `#endif` of the include guard as the last line");

  for (std::size_t k = j + 1; k + 1 < last; ++k) {
    const std::string t = trim(lines[k]);
    if (std::regex_match(t, m, std_include)) {
      const std::string header = trim(m[1]);
      if (!kAllowedStdHeaders.count(header))
        fail(name, k, "includes <" + header + ">; runtime headers may use only <cmath>, <cstdint>, <cstddef>, <limits>");
      h.std_includes.push_back(header);
      continue;
    }
    if (std::regex_match(t, m, quoted_include)) {
      const std::string header = m[1];
      if (header.rfind("runtime/", 0) != 0)
        fail(name, k, "includes \"" + header + "\"; runtime headers may include only other runtime/ headers");
      h.runtime_includes.push_back(header);
      continue;
    }
    if (std::regex_match(t, any_include)) fail(name, k, "unrecognised #include line `" + t + "`");
    if (std::regex_match(t, m, ifndef) && m[1] == guard) fail(name, k, "the include guard opens twice");
    h.body.push_back(lines[k]);
  }
  return h;
}

// Appends lines, dropping leading and trailing blank lines and runs of blank lines (left
// behind where includes were removed).
void append_lines(std::string& out, const std::vector<std::string>& lines) {
  std::size_t b = 0, e = lines.size();
  while (b < e && trim(lines[b]).empty()) ++b;
  while (e > b && trim(lines[e - 1]).empty()) --e;
  bool previous_blank = false;
  for (std::size_t k = b; k < e; ++k) {
    const bool blank = trim(lines[k]).empty();
    if (blank && previous_blank) continue;
    out += blank ? std::string() : lines[k];
    out += "\n";
    previous_blank = blank;
  }
}

struct Walker {
  const FileSet& files;
  std::set<std::string> done;
  std::vector<std::string> active;  // the include chain, for cycle detection
  std::set<std::string> std_includes;
  Amalgamation result;

  void visit(const std::string& name, const std::string& included_from) {
    if (done.count(name)) return;
    if (std::find(active.begin(), active.end(), name) != active.end())
      throw AmalgamationError(name + ": circular #include (via " + included_from + ")");
    const auto it = files.find(name);
    if (it == files.end())
      throw AmalgamationError(name + ": no such runtime header" +
                              (included_from.empty() ? std::string() : " (included from " + included_from + ")"));
    const ParsedHeader h = parse(name, it->second);
    active.push_back(name);
    for (const std::string& dep : h.runtime_includes) visit(dep, name);
    active.pop_back();
    done.insert(name);
    std_includes.insert(h.std_includes.begin(), h.std_includes.end());
    result.order.push_back(name);
    std::string& out = result.code;
    out += "// ---- " + name + " ----\n";
    const std::size_t before = out.size();
    append_lines(out, h.preamble);
    if (out.size() != before) out += "\n";
    append_lines(out, h.body);
    out += "\n";
  }
};

}  // namespace

Amalgamation amalgamate(const std::vector<std::string>& roots, const FileSet& files) {
  Walker w{files, {}, {}, {}, {}};
  for (const std::string& r : roots) w.visit(r, "");
  w.result.std_includes.assign(w.std_includes.begin(), w.std_includes.end());
  return w.result;
}

}  // namespace rotorforge::codegen
