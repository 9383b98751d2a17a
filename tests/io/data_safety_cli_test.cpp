// Data safety through the real CLI (issue 11): --out never destroys what driftlab did not write,
// results stay inside --out, hostile numbers and files stop with exit 2 naming the file, line or
// key, no output holds a NaN, and a run stopped by SIGINT/SIGTERM leaves no temporary folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include "cli_util.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;

/// Every entry below `root` with its type and, for files, a hash of the content.
std::map<std::string, std::string> Snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
       !ec && it != end; it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), root);
    const fs::file_status st = fs::symlink_status(it->path());
    std::string what = std::to_string(static_cast<int>(st.type()));
    if (fs::is_regular_file(st))
      what += ":" + std::to_string(std::hash<std::string>()(test::ReadFile(it->path().string())));
    if (fs::is_symlink(st)) what += "->" + fs::read_symlink(it->path()).string();
    out[rel.string()] = what;
  }
  return out;
}

/// A copy of the corpus' good 60-s flight in its own folder, with YAML lines appended.
struct FlightCopy {
  test::TempDir dir;
  std::string yaml;
  explicit FlightCopy(const std::string& tag, const std::string& extra_yaml = "")
      : dir("safety_" + tag) {
    const fs::path good = test::SourcePath("tests/data/bad_input/good");
    fs::create_directories(dir.path() / "flight");
    for (const char* f : {"flight.yaml", "imu.csv", "gnss.csv", "truth.csv"})
      fs::copy_file(good / f, dir.path() / "flight" / f);
    yaml = dir / "flight/flight.yaml";
    if (!extra_yaml.empty()) std::ofstream(yaml, std::ios::app) << extra_yaml;
  }
};

bool HasTempFolder(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp-") != std::string::npos || n.find(".old-") != std::string::npos) return true;
  }
  return false;
}

std::string HostName() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

// --- --out never replaces what driftlab did not write -------------------------------------

TEST(DataSafetyCli, OutRefusesEverythingThatIsNotAResultOfTheSameKind) {
  FlightCopy f("out");
  const fs::path root = f.dir.path();
  fs::create_directories(root / "mine");
  std::ofstream(root / "mine/notes.txt") << "my only copy\n";
  ASSERT_EQ(mkfifo((root / "fifo").c_str(), 0600), 0);
  fs::create_directory_symlink(root / "mine", root / "link_to_mine");
  // A previous result of another kind.
  ASSERT_EQ(test::RunCli("ins " + f.yaml + " --out " + (f.dir / "ins_result")).exit_code, 0);

  const std::vector<std::pair<std::string, std::string>> targets = {
      {f.dir / "mine", "exists and is not a driftlab"},
      {f.dir / "mine/", "exists and is not a driftlab"},
      {f.yaml, "is a file"},
      {f.dir / "flight", "exists and is not a driftlab"},
      {f.dir / "fifo", "is a FIFO"},
      {f.dir / "link_to_mine", "is a symbolic link"},
      {f.dir / "ins_result", "holds a driftlab ins result, not a compare result"},
      {"/dev/null", "is a device"},
      {"''", "expected a folder path"},
      {f.dir / "flight/flight.yaml/below", "cannot create a folder below it"},
  };
  const auto before = Snapshot(root);
  for (const auto& [target, expect] : targets) {
    SCOPED_TRACE(target);
    const auto r = test::RunCli("compare " + f.yaml + " --out " + target + " --no-figures");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
    EXPECT_EQ(Snapshot(root), before) << "nothing may change";
  }
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is still a device";

  // Every subcommand that writes a folder refuses the user's folder.
  const std::string scenario = test::SourcePath("configs/scenarios/heli_moscow_60min.yaml");
  for (const std::string& cmd : {"ins " + f.yaml, "estimate " + f.yaml + " --method kalman",
                                 "refine " + f.yaml, "simulate " + scenario}) {
    SCOPED_TRACE(cmd);
    const auto r = test::RunCli(cmd + " --out " + (f.dir / "mine"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(Snapshot(root), before);
  }
}

TEST(DataSafetyCli, APreviousResultOfTheSameKindIsReplacedAtomically) {
  FlightCopy f("replace");
  const std::string out = f.dir / "out";
  ASSERT_EQ(test::RunCli("compare " + f.yaml + " --out " + out + " --methods kalman --no-figures")
                .exit_code,
            0);
  ASSERT_TRUE(fs::exists(fs::path(out) / ".driftlab-result"));
  ASSERT_TRUE(fs::exists(fs::path(out) / "drift_kalman.csv"));
  const auto r =
      test::RunCli("compare " + f.yaml + " --out " + out + " --methods compensation --no-figures");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "drift_compensation.csv"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "drift_kalman.csv")) << "the old result is replaced";
  EXPECT_FALSE(HasTempFolder(f.dir.path()));
  // An empty folder the user made for the results is accepted.
  fs::create_directories(f.dir / "empty");
  EXPECT_EQ(test::RunCli("ins " + f.yaml + " --out " + (f.dir / "empty")).exit_code, 0);
  EXPECT_TRUE(fs::exists(f.dir / "empty/nav.csv"));
}

TEST(DataSafetyCli, AnOutputFolderHoldingAnInputIsRefused) {
  FlightCopy f("input_inside");
  const std::string out = f.dir / "out";
  ASSERT_EQ(test::RunCli("ins " + f.yaml + " --out " + out).exit_code, 0);
  // The user copies the flight into the previous result and runs on it there.
  for (const char* name : {"flight.yaml", "imu.csv", "gnss.csv", "truth.csv"})
    fs::copy_file(f.dir / ("flight/" + std::string(name)), fs::path(out) / name);
  const auto before = Snapshot(f.dir.path());
  const auto r = test::RunCli("ins " + out + "/flight.yaml --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("contains an input of this run"), std::string::npos) << r.output;
  EXPECT_EQ(Snapshot(f.dir.path()), before);
  // The parent of the flight's folder holds its inputs too.
  const auto r2 = test::RunCli("ins " + f.yaml + " --out " + f.dir.path().string());
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_EQ(Snapshot(f.dir.path()), before);
}

TEST(DataSafetyCli, StaleTemporaryFoldersOfDeadProcessesAreRemoved) {
  FlightCopy f("stale");
  const fs::path root = f.dir.path();
  // The suffix of a process id that is not running: a child that has exited and been reaped.
  auto dead_suffix = [] {
    const pid_t dead = fork();
    if (dead == 0) _exit(0);
    waitpid(dead, nullptr, 0);
    return HostName() + "-" + std::to_string(dead);
  };
  const std::string suffix = dead_suffix();
  fs::create_directories(root / ("out.tmp-" + suffix));
  std::ofstream(root / ("out.tmp-" + suffix) / ".driftlab-result") << "driftlab result: ins\n";
  std::ofstream(root / ("out.tmp-" + suffix) / "nav.csv") << "half-written\n";
  // Killed while writing its marker: nothing in the folder but an unfinished marker file.
  const std::string suffix2 = dead_suffix();
  fs::create_directories(root / ("out.tmp-" + suffix2));
  std::ofstream(root / ("out.tmp-" + suffix2) / ".driftlab-result") << "drift";
  // Same pattern, but not ours (no marker, not empty): a user's folder is never removed.
  fs::create_directories(root / ("out.tmp-" + suffix + "0"));
  std::ofstream(root / ("out.tmp-" + suffix + "0") / "mine.txt") << "keep\n";
  const auto r = test::RunCli("ins " + f.yaml + " --out " + (f.dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(root / ("out.tmp-" + suffix)));
  EXPECT_FALSE(fs::exists(root / ("out.tmp-" + suffix2)));
  EXPECT_TRUE(fs::exists(root / ("out.tmp-" + suffix + "0") / "mine.txt"));
}

// --- hostile numbers, files and keys: exit 2 with the file, line or key --------------------

struct Hostile {
  std::string tag, yaml_extra, cmd, expect;
};

TEST(DataSafetyCli, HostileNumbersStopWithTheKeyAndNoOutput) {
  const std::vector<Hostile> cases = {
      {"nav_rate_huge", "ins: {nav_rate_hz: 1e300}\n", "ins",
       "flight.yaml:9: ins.nav_rate_hz: expected a number in [0.001, 1000], got 1e+300"},
      {"nav_rate_tiny", "ins: {nav_rate_hz: 1e-300}\n", "ins", "ins.nav_rate_hz: expected a"},
      {"history_rate", "compensation: {history_rate_hz: 1e12}\n", "compare",
       "compensation.history_rate_hz: expected a number in [0.001, 1000]"},
      {"drift_sigma", "kalman: {drift_sigma_deg_per_h: 1e300}\n", "compare",
       "kalman.drift_sigma_deg_per_h: expected a number in (0, 100000], got 1e+300"},
      {"smoother_iter", "smoother: {max_iterations: 0}\n", "compare",
       "smoother.max_iterations: expected an integer in [1, 1000]"},
      {"duplicate_key", "end_t_s: 50\nend_t_s: 40\n", "ins",
       "flight.yaml:10: end_t_s: key given twice (first on line 9)"},
      {"duplicate_nested", "kalman: {gate_chi2: 9, gate_chi2: 16}\n", "compare",
       "kalman.gate_chi2: key given twice"},
      {"methods_twice", "compare: {methods: [kalman, kalman]}\n", "compare",
       "compare.methods: method 'kalman' is named twice"},
  };
  for (const Hostile& c : cases) {
    SCOPED_TRACE(c.tag);
    FlightCopy f(c.tag, c.yaml_extra);
    const auto r = test::RunCli(c.cmd + " " + f.yaml + " --out " + (f.dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(f.dir / "out"));
    EXPECT_FALSE(HasTempFolder(f.dir.path()));
  }
}

TEST(DataSafetyCli, TheInitialStateIsRangeChecked) {
  FlightCopy f("initial");
  std::string y = test::ReadFile(f.yaml);
  y.replace(y.find("h_m: 600.000000"), 15, "h_m: -1e7");
  std::ofstream(f.yaml) << y;
  const auto r = test::RunCli("compare " + f.yaml + " --out " + (f.dir / "out") + " --no-figures");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("initial.h_m: expected a number in [-1000, 100000], got -1e+07"),
            std::string::npos)
      << r.output;
}

TEST(DataSafetyCli, AbsurdGnssSigmaInOneRowStopsAtThatRow) {
  FlightCopy f("gnss_sigma");
  std::string g = test::ReadFile(f.dir / "flight/gnss.csv");
  // Row 5 (line 6): its sigma_v_mps column becomes 1e155.
  size_t pos = 0;
  for (int line = 0; line < 5; ++line) pos = g.find('\n', pos) + 1;
  const size_t eol = g.find('\n', pos);
  std::string row = g.substr(pos, eol - pos);
  const size_t c7 = [&] {
    size_t p = 0;
    for (int k = 0; k < 7; ++k) p = row.find(',', p) + 1;
    return p;
  }();
  row = row.substr(0, c7) + "1e155" + row.substr(row.find(',', c7));
  g = g.substr(0, pos) + row + g.substr(eol);
  std::ofstream(f.dir / "flight/gnss.csv") << g;
  const auto r = test::RunCli("compare " + f.yaml + " --out " + (f.dir / "out") + " --no-figures");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gnss.csv:6: sigma_v_mps 1e+155 outside (0, 100] m/s"), std::string::npos)
      << r.output;
}

TEST(DataSafetyCli, CliNumbersAreChecked) {
  FlightCopy f("cli_numbers");
  for (const char* drift : {"nan,0,0", "inf,0,0", "1e400,0,0", "0,-1e6,0"}) {
    SCOPED_TRACE(drift);
    const auto r =
        test::RunCli("ins " + f.yaml + " --out " + (f.dir / "out") + " --drift-deg-per-h " + drift);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--drift-deg-per-h"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(f.dir / "out"));
  }
  const auto twice = test::RunCli("compare " + f.yaml + " --out " + (f.dir / "out") +
                                  " --methods kalman,kalman --no-figures");
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("--methods: method 'kalman' is named twice"), std::string::npos)
      << twice.output;
  const auto unknown = test::RunCli("compare " + f.yaml + " --out " + (f.dir / "out") +
                                    " --methods kalman,magic --no-figures");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("unknown method 'magic'"), std::string::npos);
  const auto seed =
      test::RunCli("simulate " + test::SourcePath("configs/scenarios/heli_demo_30min.yaml") +
                   " --out " + (f.dir / "out") + " --seed -3");
  EXPECT_EQ(seed.exit_code, 2) << seed.output;
  EXPECT_NE(seed.output.find("--seed"), std::string::npos) << seed.output;
}

TEST(DataSafetyCli, NonRegularInputFilesAreRefusedWithoutBlocking) {
  FlightCopy f("fifo");
  const fs::path root = f.dir.path();
  ASSERT_EQ(mkfifo((root / "imu.fifo").c_str(), 0600), 0);
  fs::create_symlink(root / "loop_a", root / "loop_b");
  fs::create_symlink(root / "loop_b", root / "loop_a");
  const std::string orig = test::ReadFile(f.yaml);
  const std::vector<std::pair<std::string, std::string>> files = {
      {(root / "imu.fifo").string(), "is a FIFO (named pipe), expected a regular file"},
      {"/dev/zero", "is a device, expected a regular file"},
      {(root / "loop_a").string(), "is a loop of symbolic links"},
      {root.string(), "is a folder, expected a regular file"},
  };
  for (const auto& [file, expect] : files) {
    SCOPED_TRACE(file);
    std::string y = orig;
    y.replace(y.find("file: imu.csv"), 13, "file: " + file);
    std::ofstream(f.yaml) << y;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = test::RunCli("ins " + f.yaml + " --out " + (f.dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("imu.file: file '" + file + "' " + expect), std::string::npos)
        << r.output;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0)
        << "must not block or read a device until memory runs out";
  }
  // The flight file itself as a FIFO.
  const auto r = test::RunCli("ins " + (f.dir / "imu.fifo") + " --out " + (f.dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(DataSafetyCli, MessagesAreReadable) {
  FlightCopy f("messages");
  const std::string imu_path = f.dir / "flight/imu.csv";
  std::string imu = test::ReadFile(imu_path);
  // A UTF-8 byte-order mark (a spreadsheet export) is not part of the first column's name.
  std::ofstream(imu_path) << "\xEF\xBB\xBF" << imu;
  const auto bom = test::RunCli("ins " + f.yaml + " --out " + (f.dir / "out_bom"));
  EXPECT_EQ(bom.exit_code, 0) << bom.output;
  // A 1 MB field is quoted in part, not echoed whole.
  const size_t row3 = imu.find('\n', imu.find('\n', imu.find('\n') + 1) + 1) + 1;
  const size_t comma = imu.find(',', row3);
  imu = imu.substr(0, comma + 1) + std::string(1 << 20, 'x') + imu.substr(imu.find(',', comma + 1));
  std::ofstream(imu_path) << imu;
  const auto big = test::RunCli("ins " + f.yaml + " --out " + (f.dir / "out_big"));
  EXPECT_EQ(big.exit_code, 2) << big.output.substr(0, 400);
  EXPECT_NE(big.output.find("imu.csv:4: column 'dtheta_x_rad': expected a number, got 'xxx"),
            std::string::npos)
      << big.output.substr(0, 400);
  EXPECT_NE(big.output.find("(1048576 characters)"), std::string::npos);
  EXPECT_LT(big.output.size(), 1000u);
}

TEST(DataSafetyCli, HostileScenariosStopWithTheKey) {
  test::TempDir tmp("safety_scenario");
  const std::string base =
      "name: hostile\nstart: {lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0, speed_mps: 50.0}\n";
  const std::string straight = "segments: [{type: straight, duration_s: 60}]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {straight + "imu: {rate_hz: 3e9}\n",
       "imu.rate_hz: expected a number in [1, 10000], got 3e+09"},
      {straight + "imu: {rate_hz: 4294967296}\n", "imu.rate_hz: expected a number in [1, 10000]"},
      {straight + "truth_rate_hz: 1e-300\n", "truth_rate_hz: expected a number in [0.001, 10000]"},
      {straight + "gnss: {rate_hz: 30}\n", "gnss.rate_hz: the GNSS period must be a whole number"},
      {"segments: [{type: turn, angle_deg: 90, rate_deg_s: 0}]\n",
       "segments[0].rate_deg_s: expected a number in (0, 100], got 0"},
      {"segments: [{type: straight, duration_s: 1e9}]\n", "segments[0].duration_s: expected"},
      {"segments: [{type: straight, duration_s: 900000}]\n", "IMU samples (shorten it"},
      {"segments: [{type: turn, angle_deg: 1, rate_deg_s: 10, ramp_s: 5}]\n",
       "segments[0]: segment too short for its ramps"},
  };
  int i = 0;
  for (const auto& [extra, expect] : cases) {
    SCOPED_TRACE(extra);
    const std::string path = tmp / ("s" + std::to_string(i++) + ".yaml");
    std::ofstream(path) << base << extra;
    const auto r = test::RunCli("simulate " + path + " --out " + (tmp / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(tmp / "out"));
  }
}

// --- SIGINT / SIGTERM leave no temporary folder ---------------------------------------------

/// Start `driftlab args...`; once a temporary folder has appeared in `watch` (or at once when
/// `watch` is empty), wait `delay_s` more and send `sig`. Returns the exit code, 1000 + the signal
/// when it killed the process, or -1.
int RunAndSignal(const std::vector<std::string>& args, int sig, double delay_s,
                 const fs::path& watch = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string cli = DRIFTLAB_CLI;
    argv.push_back(cli.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (!watch.empty()) {
    // Poll for the temporary folder (the run has got past loading), or the end of the run.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!HasTempFolder(watch) && std::chrono::steady_clock::now() < give_up) {
      if (waitpid(pid, &status, WNOHANG) == pid)
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  kill(pid, sig);
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 1000 + WTERMSIG(status);
  return -1;
}

TEST(DataSafetyCli, SignalsRemoveTheTemporaryFolder) {
  const std::string demo = test::SourcePath("configs/heli_demo_30min.yaml");
  test::TempDir tmp("safety_signals");
  FlightCopy f("signals_flight");
  std::ofstream(tmp / "manifest.yaml") << "flights: [" << f.yaml << "]\n";
  int interrupted_mid_run = 0, runs_mid_run = 0;
  for (int sig : {SIGTERM, SIGINT}) {
    // -1: a fixed 50 ms after the start (early, maybe before any folder exists); else that long
    // after the temporary folder appeared (mid-run: writing, estimating, re-running).
    for (double delay : {-1.0, 0.0, 0.5, 1.5}) {
      SCOPED_TRACE("signal " + std::to_string(sig) + ", delay " + std::to_string(delay) + " s");
      const std::string out = tmp / "out";
      const int rc = delay < 0
                         ? RunAndSignal({"compare", demo, "--out", out, "--no-figures"}, sig, 0.05)
                         : RunAndSignal({"compare", demo, "--out", out, "--no-figures"}, sig, delay,
                                        tmp.path());
      if (delay >= 0) {
        ++runs_mid_run;
        if (rc == 128 + sig) ++interrupted_mid_run;
      }
      // 1000 + sig: the signal came before main() installed its handler; nothing was written.
      EXPECT_TRUE(rc == 0 || rc == 128 + sig || rc == 1000 + sig) << "exit " << rc;
      EXPECT_FALSE(HasTempFolder(tmp.path())) << "a temporary folder survived";
      if (rc != 0) {
        EXPECT_FALSE(fs::exists(out)) << "nothing half-written";
      }
      fs::remove_all(out);
      const int rb =
          RunAndSignal({"batch", tmp / "manifest.yaml", "--out", tmp / "batch", "--no-figures"},
                       sig, delay < 0 ? 0.05 : delay / 10, delay < 0 ? fs::path() : tmp.path());
      EXPECT_TRUE(rb == 0 || rb == 128 + sig || rb == 1000 + sig) << "batch exit " << rb;
      EXPECT_FALSE(HasTempFolder(tmp.path())) << "a temporary folder of batch survived";
      fs::remove_all(tmp / "batch");
    }
  }
  EXPECT_GE(interrupted_mid_run, runs_mid_run - 2) << "the runs must have been caught mid-way";
  // SIGKILL cannot be caught: the next run removes what it left.
  const int rk = RunAndSignal({"compare", demo, "--out", tmp / "out", "--no-figures"}, SIGKILL, 0.2,
                              tmp.path());
  EXPECT_EQ(rk, 1000 + SIGKILL);
  EXPECT_TRUE(HasTempFolder(tmp.path()));
  EXPECT_EQ(test::RunCli("ins " + f.yaml + " --out " + (tmp / "out")).exit_code, 0);
  EXPECT_FALSE(HasTempFolder(tmp.path())) << "the next run removes the stale folder";
}

}  // namespace
}  // namespace driftlab
