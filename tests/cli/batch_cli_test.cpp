// batch through the real CLI: shards cover a manifest exactly once, --resume after a kill redoes
// only the unfinished flights, merge refuses a folder that does not hold each flight once, and
// bad manifests (flight names that are not one folder name, unknown methods, bad --jobs/--shard)
// stop with exit 2 before anything is written (issues 11 and 17).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <thread>

#include "cli_util.h"
#include "test_util.h"

namespace driftlab {
namespace {

namespace fs = std::filesystem;
using test::RunCli;
using test::TempDir;

const char* const kScenario = test::kShortScenario;

/// One simulated flight in `tmp`/sim and `n` flight files f<i>.yaml beside it that share its
/// data under distinct names; returns their names.
std::vector<std::string> MakeFlights(const TempDir& tmp, int n) {
  std::ofstream(tmp / "scenario.yaml") << kScenario;
  EXPECT_EQ(RunCli("simulate " + (tmp / "scenario.yaml") + " --out " + (tmp / "sim")).exit_code, 0);
  const std::string y = test::ReadFile(tmp / "sim/flight.yaml");
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    std::string fy = y;
    const std::string name = "flight" + std::to_string(i);
    fy.replace(fy.find("name: short"), 11, "name: " + name);
    std::ofstream(tmp / ("sim/f" + std::to_string(i) + ".yaml")) << fy;
    names.push_back(name);
  }
  return names;
}

void WriteManifest(const std::string& path, int n, const std::string& methods) {
  std::ofstream m(path);
  m << "flights:\n";
  for (int i = 0; i < n; ++i) m << "  - sim/f" << i << ".yaml\n";
  if (!methods.empty()) m << "methods: [" << methods << "]\n";
}

/// results.csv without its last column (wall_s).
std::vector<std::string> RowsWithoutWallTime(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(test::ReadFile(csv));
  std::string line;
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

/// The complete flight folders of a batch folder (those holding rows.csv).
std::set<std::string> CompleteFlights(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (fs::exists(it->path() / "rows.csv") &&
        it->path().filename().string().find(".tmp-") == std::string::npos)
      out.insert(it->path().filename().string());
  return out;
}

std::set<std::string> TempFolders(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().find(".tmp-") != std::string::npos)
      out.insert(it->path().filename().string());
  return out;
}

/// The names of the flights a batch run reported as done ("[i/n] NAME done").
std::set<std::string> DoneFlights(const std::string& output) {
  std::set<std::string> out;
  const std::regex re(R"(\] (\S+) done)");
  for (std::sregex_iterator it(output.begin(), output.end(), re), end; it != end; ++it)
    out.insert((*it)[1]);
  return out;
}

/// Every file below `root` (relative path -> size and FNV-1a of its content).
std::map<std::string, std::string> ListAndHash(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = fs::relative(e.path(), root).string();
    if (!e.is_regular_file()) {
      out[rel] = "dir";
      continue;
    }
    const std::string bytes = test::ReadFile(e.path().string());
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    out[rel] = std::to_string(bytes.size()) + ":" + std::to_string(h);
  }
  return out;
}

TEST(BatchCli, ShardsCoverTheManifestExactlyOnceAndMergeGivesTheRowsOfOneBatch) {
  TempDir tmp("batch_shards");
  const int kFlights = 8;
  const auto names = MakeFlights(tmp, kFlights);
  WriteManifest(tmp / "manifest.yaml", kFlights, "kalman, compensation");
  const auto whole = RunCli("batch " + (tmp / "manifest.yaml") + " --jobs 2 --no-figures --out " +
                            (tmp / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto reference = RowsWithoutWallTime(tmp / "whole/results.csv");
  ASSERT_EQ(reference.size(), 1u + 2 * kFlights);
  for (int n : {1, 2, 3, 7}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    const std::string out = tmp / ("sharded" + std::to_string(n));
    std::map<std::string, int> runs;  // flight -> how many shards ran it
    for (int k = 0; k < n; ++k) {
      const auto r = RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --shard " +
                            std::to_string(k) + "/" + std::to_string(n) + " --out " + out);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      EXPECT_FALSE(fs::exists(out + "/results.csv")) << "a shard leaves results.csv to merge";
      for (const std::string& f : DoneFlights(r.output)) {
        ++runs[f];
        const int i = std::stoi(f.substr(6));
        EXPECT_EQ(i % n, k) << f << " belongs to shard " << i % n;
      }
    }
    EXPECT_EQ(runs.size(), static_cast<size_t>(kFlights));
    for (const auto& [f, count] : runs) EXPECT_EQ(count, 1) << f;
    EXPECT_EQ(CompleteFlights(out), std::set<std::string>(names.begin(), names.end()));
    const auto m = RunCli("merge " + out + " --manifest " + (tmp / "manifest.yaml"));
    ASSERT_EQ(m.exit_code, 0) << m.output;
    EXPECT_EQ(RowsWithoutWallTime(out + "/results.csv"), reference);
  }
}

/// Starts `driftlab ARGS` in the background; returns its pid (output into `log`).
pid_t StartCli(const std::string& args, const std::string& log) {
  const std::string cmd = "exec " + std::string(DRIFTLAB_CLI) + " " + args + " >" + log + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(BatchCli, ResumeAfterAKillRedoesOnlyTheUnfinishedFlightsAndMergeNeverCountsThem) {
  TempDir tmp("batch_resume");
  const int kFlights = 6;
  const auto names = MakeFlights(tmp, kFlights);
  WriteManifest(tmp / "manifest.yaml", kFlights, "");  // every method: about 1 s per flight
  const std::string out = tmp / "out";
  const pid_t pid = StartCli("batch " + (tmp / "manifest.yaml") + " --no-figures --out " + out,
                             tmp / "killed.log");
  ASSERT_GT(pid, 0);
  // Kill (SIGKILL: no clean-up at all) once two flights are complete and a third is being
  // written.
  bool killed = false;
  for (int ms = 0; ms < 120000 && !killed; ms += 2) {
    if (CompleteFlights(out).size() >= 2 && !TempFolders(out).empty()) {
      ::kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(killed) << test::ReadFile(tmp / "killed.log");
  const std::set<std::string> complete = CompleteFlights(out);
  const std::set<std::string> half = TempFolders(out);
  ASSERT_GE(complete.size(), 2u);
  ASSERT_LT(complete.size(), static_cast<size_t>(kFlights));
  ASSERT_FALSE(half.empty()) << "the killed run left its half-written folder";

  // merge: the unfinished flights are missing (the half-written one named as unfinished).
  const auto m = RunCli("merge " + out + " --manifest " + (tmp / "manifest.yaml"));
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_FALSE(fs::exists(out + "/results.csv"));
  EXPECT_NE(m.output.find("missing (" + std::to_string(kFlights - complete.size()) + ")"),
            std::string::npos)
      << m.output;
  for (const std::string& f : names) {
    if (complete.count(f))
      EXPECT_EQ(m.output.find(f), std::string::npos) << f << " is complete\n" << m.output;
    else
      EXPECT_NE(m.output.find(f), std::string::npos) << f << " is named as missing";
  }
  EXPECT_NE(m.output.find("unfinished: " + *half.begin()), std::string::npos) << m.output;

  // --resume: only the unfinished flights run.
  const auto r = RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --resume --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(complete.size()) + " already complete (skipped), " +
                          std::to_string(kFlights - complete.size()) + " to run"),
            std::string::npos)
      << r.output;
  std::set<std::string> expected_runs;
  for (const std::string& f : names)
    if (!complete.count(f)) expected_runs.insert(f);
  EXPECT_EQ(DoneFlights(r.output), expected_runs);
  EXPECT_TRUE(TempFolders(out).empty()) << "the next run removes the dead run's folder";
  // The same table as an uninterrupted batch.
  const auto whole =
      RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --out " + (tmp / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(RowsWithoutWallTime(out + "/results.csv"),
            RowsWithoutWallTime(tmp / "whole/results.csv"));
  // A second --resume has nothing to do (and writes the same table).
  const std::string table = test::ReadFile(out + "/results.csv");
  const auto again =
      RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --resume --out " + out);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(DoneFlights(again.output).empty()) << again.output;
  EXPECT_EQ(test::ReadFile(out + "/results.csv"), table);
}

TEST(BatchCli, MergeRefusesMissingHalfWrittenDuplicatedExtraAndStaleFlights) {
  TempDir tmp("batch_merge");
  const int kFlights = 3;
  MakeFlights(tmp, kFlights);
  WriteManifest(tmp / "manifest.yaml", kFlights, "compensation");
  const std::string out = tmp / "out";
  ASSERT_EQ(RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --out " + out).exit_code, 0);
  const std::string merge = "merge " + out + " --manifest " + (tmp / "manifest.yaml");
  ASSERT_EQ(RunCli(merge).exit_code, 0);
  const std::string good = test::ReadFile(out + "/results.csv");

  // A flight missing, its half-written copy (a killed run's temporary folder) beside it.
  fs::rename(out + "/flight1", out + "/flight1.tmp-otherhost-4242");
  auto r = RunCli(merge);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing (1): flight1 (unfinished: flight1.tmp-otherhost-4242)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(test::ReadFile(out + "/results.csv"), good) << "a refused merge writes nothing";
  // A folder that lacks a file merge needs is not complete either.
  fs::copy(out + "/flight1.tmp-otherhost-4242", out + "/flight1", fs::copy_options::recursive);
  fs::remove(out + "/flight1/rows.csv");
  r = RunCli(merge);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("flight1 (no rows.csv"), std::string::npos) << r.output;
  fs::remove_all(out + "/flight1");
  fs::rename(out + "/flight1.tmp-otherhost-4242", out + "/flight1");
  ASSERT_EQ(RunCli(merge).exit_code, 0);

  // The same flight twice (a copy under another name).
  fs::copy(out + "/flight2", out + "/flight2_copy", fs::copy_options::recursive);
  r = RunCli(merge);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("duplicated (1): flight2_copy"), std::string::npos) << r.output;
  fs::remove_all(out + "/flight2_copy");

  // A flight that is not in the manifest.
  WriteManifest(tmp / "two.yaml", 2, "compensation");
  r = RunCli("merge " + out + " --manifest " + (tmp / "two.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("extra (1): flight2"), std::string::npos) << r.output;

  // Other methods than those run.
  WriteManifest(tmp / "other_methods.yaml", kFlights, "compensation, kalman");
  r = RunCli("merge " + out + " --manifest " + (tmp / "other_methods.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stale (3)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run with methods compensation, the manifest asks for "
                          "compensation,kalman"),
            std::string::npos)
      << r.output;
  // ... and --resume redoes exactly those.
  r = RunCli("batch " + (tmp / "other_methods.yaml") + " --no-figures --resume --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(DoneFlights(r.output).size(), 3u) << r.output;

  // Not a batch folder at all.
  r = RunCli("merge " + (tmp / "sim") + " --manifest " + (tmp / "manifest.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a driftlab batch folder"), std::string::npos) << r.output;
}

struct BadManifest {
  std::string label;
  std::vector<std::string> names;  // one flight file per name ("" -> name: '')
  std::string methods;
  std::string expect;  // in the message
};

TEST(BatchCli, BadFlightNamesAndMethodsStopBeforeAnythingIsWritten) {
  TempDir tmp("batch_names");
  MakeFlights(tmp, 1);
  const std::string base = test::ReadFile(tmp / "sim/f0.yaml");
  const std::vector<BadManifest> cases = {
      {"escape", {"ok", "../escaped"}, "", "f1.yaml:2: name: flight name '../escaped'"},
      {"empty", {"''"}, "", "f0.yaml:2: name: flight name '' is empty"},
      {"dot", {"."}, "", "name: flight name '.'"},
      {"dot-slash", {"x", "./x"}, "", "f1.yaml:2: name: flight name './x' holds a path separator"},
      {"twice", {"x", "x"}, "", "f1.yaml:2: name: flight name 'x' is also the name of"},
      {"case", {"Flight", "flight"}, "", "differs only in case"},
      {"absolute", {"/tmp/abs"}, "", "holds a path separator"},
      {"hidden", {".hidden"}, "", "starts with '.'"},
      {"temp", {"x.tmp-host-1"}, "", "holds '.tmp-'"},
      {"method", {"ok"}, "kalman, kalmann", "manifest.yaml:2: methods: unknown method 'kalmann'"},
      {"method-twice", {"ok"}, "kalman, kalman", "method 'kalman' is listed twice"},
  };
  for (const BadManifest& c : cases) {
    SCOPED_TRACE(c.label);
    const fs::path dir = tmp.path() / c.label;
    fs::create_directories(dir);
    std::string manifest = "flights: [";
    for (size_t i = 0; i < c.names.size(); ++i) {
      std::string y = base;
      y.replace(y.find("name: flight0"), 13, "name: " + c.names[i]);
      std::ofstream(dir / ("f" + std::to_string(i) + ".yaml"))
          << std::regex_replace(y, std::regex("file: "), "file: ../sim/");
      manifest += (i ? ", f" : "f") + std::to_string(i) + ".yaml";
    }
    manifest += "]\n";
    if (!c.methods.empty()) manifest += "methods: [" + c.methods + "]\n";
    std::ofstream(dir / "manifest.yaml") << manifest;
    const auto before = ListAndHash(tmp.path());
    const auto r = RunCli("batch " + (dir / "manifest.yaml").string() + " --no-figures --out " +
                          (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_EQ(ListAndHash(tmp.path()), before) << "nothing written, inside or outside --out";
  }
}

TEST(BatchCli, JobsAndShardAreRangeChecked) {
  TempDir tmp("batch_args");
  MakeFlights(tmp, 1);
  WriteManifest(tmp / "manifest.yaml", 1, "compensation");
  const std::string cmd = "batch " + (tmp / "manifest.yaml") + " --out " + (tmp / "out") + " ";
  for (const char* a : {"--jobs 0", "--jobs 65", "--jobs -3", "--jobs two"}) {
    SCOPED_TRACE(a);
    const auto r = RunCli(cmd + a);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--jobs"), std::string::npos) << r.output;
  }
  for (const char* a : {"3/3", "-1/2", "1/0", "0/0", "2", "a/b", "1/2/3", " /2", "1/99999999"}) {
    SCOPED_TRACE(a);
    const auto r = RunCli(cmd + "--shard '" + a + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--shard: expected K/N with 0 <= K < N"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp / "out"));
  // A shard with no flight of a short manifest is fine: there is nothing to do.
  const auto r = RunCli(cmd + "--shard 5/7 --no-figures");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 of 1 flights in this run"), std::string::npos) << r.output;
}

TEST(BatchCli, ResultsCsvQuotesNamesPerRfc4180) {
  TempDir tmp("batch_quote");
  MakeFlights(tmp, 1);
  std::string y = test::ReadFile(tmp / "sim/f0.yaml");
  y.replace(y.find("name: flight0"), 13, "name: 'a,\"b'");
  std::ofstream(tmp / "sim/f0.yaml") << y;
  WriteManifest(tmp / "manifest.yaml", 1, "compensation");
  const auto r =
      RunCli("batch " + (tmp / "manifest.yaml") + " --no-figures --out " + (tmp / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(tmp / "out/a,\"b/summary.json"));
  const auto rows = RowsWithoutWallTime(tmp / "out/results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].rfind("\"a,\"\"b\",compensation,", 0), 0u) << rows[1];
  EXPECT_EQ(RunCli("merge " + (tmp / "out") + " --manifest " + (tmp / "manifest.yaml")).exit_code,
            0);
}

TEST(BatchCli, PlainBatchOnAPreviousFolderRedoesItsFlightsAndRefusesAnotherManifests) {
  TempDir tmp("batch_again");
  MakeFlights(tmp, 3);
  WriteManifest(tmp / "manifest.yaml", 3, "compensation");
  const std::string out = tmp / "out";
  const std::string run = "batch " + (tmp / "manifest.yaml") + " --no-figures --out " + out;
  ASSERT_EQ(RunCli(run).exit_code, 0);
  auto r = RunCli(run);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(DoneFlights(r.output).size(), 3u) << "without --resume every flight is redone";
  EXPECT_EQ(RowsWithoutWallTime(out + "/results.csv").size(), 4u);
  // A manifest without flight2: the folder holds a flight that is not its own.
  WriteManifest(tmp / "two.yaml", 2, "compensation");
  const auto before = ListAndHash(tmp.path());
  r = RunCli("batch " + (tmp / "two.yaml") + " --no-figures --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("extra: flight2"), std::string::npos) << r.output;
  EXPECT_EQ(ListAndHash(tmp.path()), before);
}

}  // namespace
}  // namespace driftlab
