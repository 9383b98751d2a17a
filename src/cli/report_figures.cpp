#include "report_figures.h"

#include <cstdlib>
#include <filesystem>

namespace driftlab::cli {
namespace {

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ScriptPath() {
  if (const char* env = std::getenv("DRIFTLAB_REPORT_SCRIPT")) return env;
  return std::string(DRIFTLAB_SOURCE_DIR) + "/tools/report.py";
}

/// Debian's interpreter first: the python3 on PATH may be another one without matplotlib.
std::string FindPython() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(py) + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

}  // namespace

std::string DrawReport(const std::string& dir) {
  const std::string script = ScriptPath();
  if (!std::filesystem::exists(script)) return "report script " + script + " not found";
  const std::string py = FindPython();
  if (py.empty()) return "no python3 with matplotlib and numpy (install python3-matplotlib)";
  const std::string cmd = py + " " + Quote(script) + " " + Quote(dir) + " >&2";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return "report script failed (exit " + std::to_string(rc) + ")";
  return "";
}

}  // namespace driftlab::cli
