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
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

bool run_gnuplot(const std::string& script, const std::string& workdir) {
  if (!gnuplot_available()) return false;
  const std::string path = workdir + "/.plot-" + std::to_string(::getpid()) + ".gp";
  {
    std::ofstream f(path);
    f << script;
  }
  const std::string cmd = "cd " + gp_quote(workdir) + " && gnuplot " + gp_quote(path) + " 2>&1";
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
