// Helpers for the end-to-end tests that run the real CLI.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace driftlab::test {

struct CliResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Run `driftlab ARGS` (shell words) and capture its output.
inline CliResult RunCli(const std::string& args) {
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("driftlab_cli_" + std::to_string(::getpid()) + ".log"))
                              .string();
  const std::string cmd = std::string(DRIFTLAB_CLI) + " " + args + " >" + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  std::filesystem::remove(log);
  return r;
}

/// A fresh temporary folder, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() /
              ("driftlab_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A short scenario (4 minutes and a turn, 50 Hz IMU, 5 Hz GNSS) for the CLI tests.
inline constexpr const char* kShortScenario = R"(name: short
start: {lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0, speed_mps: 50.0}
imu: {rate_hz: 50, gyro_drift_deg_per_h: [2.0, -1.5, 1.0], arw_deg_per_sqrt_h: 0.005}
gnss: {rate_hz: 5, sigma_v_mps: 0.05}
segments:
  - {type: straight, duration_s: 120}
  - {type: turn, angle_deg: 180, rate_deg_s: 3}
  - {type: straight, duration_s: 120}
)";

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace driftlab::test
