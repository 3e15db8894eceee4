#include "design/report/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace rotorforge::report {

bool gnuplot_available() {
  static const bool ok = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return ok;
}

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    // Inside '...' gnuplot expands nothing (no backquote, no @macro, no escape); a line
    // break would end the string and the command, so control characters become spaces.
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += ' ';
    else out += c;
  }
  return out + "'";
}

namespace {

// For /bin/sh: inside single quotes only ' itself needs care ('\'').
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

}  // namespace

bool run_gnuplot(const std::string& script, const std::string& workdir) {
  if (!gnuplot_available()) return false;
  // gnuplot runs inside workdir (the scripts name their data and image files relative to
  // it), so it is given the script's name there, not a path that may itself be relative.
  const std::string name = ".plot-" + std::to_string(::getpid()) + ".gp";
  const std::string path = workdir + "/" + name;
  {
    std::ofstream f(path);
    f << script;
    if (!f) {
      std::cerr << "warning: gnuplot skipped: cannot write " << path << "\n";
      return false;
    }
  }
  const std::string cmd = "cd " + shell_quote(workdir) + " && gnuplot " + shell_quote(name) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  if (p) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
  }
  const int rc = p ? ::pclose(p) : -1;
  std::remove(path.c_str());
  if (rc != 0) {
    std::cerr << "warning: gnuplot failed: " << out << "\n";
    return false;
  }
  return true;
}

}  // namespace rotorforge::report
