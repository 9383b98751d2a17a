// driftlab bench: reproducible speed and memory figures on a generated flight.
#include <sys/resource.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/harness/compare.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "estimator_factory.h"

namespace driftlab::cli {
namespace {

namespace fs = std::filesystem;

double Seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

/// The process's peak over the steps so far (the kernel's own high-water mark is reset per step).
double g_process_peak_mb = 0.0;

/// The resident high-water mark since the last ResetPeakRss (VmHWM; getrusage's peak where
/// /proc is missing).
double StepPeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  double mb = u.ru_maxrss / 1024.0;  // kB on Linux
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "VmHWM:", 6) == 0) mb = std::strtod(line + 6, nullptr) / 1024.0;
    std::fclose(f);
  }
  g_process_peak_mb = std::max(g_process_peak_mb, mb);
  return mb;
}

double PeakRssMb() {
  StepPeakRssMb();
  return g_process_peak_mb;
}

/// Start a step's own peak: Linux resets the resident high-water mark (VmHWM) to the current
/// resident size on "5" in /proc/self/clear_refs (a no-op elsewhere). Memory that earlier steps
/// freed is first handed back to the kernel (main() has glibc keep it for reuse), so that a
/// step's peak is what it holds and needs, not what the ones before it left.
void ResetPeakRss() {
  StepPeakRssMb();  // the peak up to here counts for the process
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Print mechanization, estimator and compare speed and peak memory on a generated flight");
  struct Args {
    std::string scenario =
        std::string(DRIFTLAB_SOURCE_DIR) + "/configs/scenarios/heli_moscow_60min.yaml";
    double hours = 1.0;
    std::vector<std::string> methods = {"kalman", "kalman_rts", "compensation", "smoother"};
    std::string formulation;        // empty: the smoother's default
    double node_interval_s = -1.0;  // < 0: the smoother's default
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scenario", args->scenario, "scenario YAML (repeated to fill --hours)")
      ->capture_default_str();
  cmd->add_option("--hours", args->hours, "flight length in hours")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 24.0));
  cmd->add_option("--methods", args->methods, "methods to time")->delimiter(',');
  cmd->add_option("--smoother-formulation", args->formulation,
                  "smoother.formulation for the smoother (default: the smoother's default)")
      ->check(CLI::IsMember({"linear", "factor_graph"}));
  cmd->add_option("--smoother-node-interval", args->node_interval_s,
                  "smoother.node_interval_s for the factor graph (default: the smoother's)");
  cmd->callback([args]() {
    sim::Scenario sc = io::LoadScenario(args->scenario);
    // Repeat the profile's segments until the flight is long enough, then cut the last leg.
    const auto segments = sc.profile.segments;
    while (sc.profile.DurationS() < args->hours * 3600.0 - 1e-6)
      sc.profile.segments.insert(sc.profile.segments.end(), segments.begin(), segments.end());
    while (sc.profile.DurationS() > args->hours * 3600.0 + 1e-6 && sc.profile.segments.size() > 1) {
      auto& last = sc.profile.segments.back();
      const double excess = sc.profile.DurationS() - args->hours * 3600.0;
      if (last.type == sim::Segment::Type::kStraight && last.duration_s > excess + 1.0) {
        last.duration_s -= excess;
        break;
      }
      sc.profile.segments.pop_back();
    }
    std::fprintf(stderr, "bench: simulating %.2f h of %s at %.0f Hz IMU...\n",
                 sc.profile.DurationS() / 3600.0, sc.name.c_str(), sc.imu.rate_hz);
    // The methods run on the flight as a user's run loads it: from the CSV files of the
    // simulation, in a scratch folder removed at the end.
    const fs::path scratch =
        fs::temp_directory_path() / ("driftlab_bench_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    struct Remove {
      fs::path p;
      ~Remove() {
        std::error_code ec;
        fs::remove_all(p, ec);
      }
    } remove_scratch{scratch};
    auto t = std::chrono::steady_clock::now();
    double t_sim = 0.0, t_write = 0.0;
    size_t sim_rss_mb = 0;
    {
      const sim::SimOutput sim = sim::Simulate(sc, {});
      t_sim = Seconds(t);
      sim_rss_mb = static_cast<size_t>(PeakRssMb());
      t = std::chrono::steady_clock::now();
      io::WriteSimulation(sim, scratch.string());
      t_write = Seconds(t);
    }
    std::printf("driftlab bench: %s at %.0f Hz IMU\n", sc.name.c_str(), sc.imu.rate_hz);
    // The peak resident memory only grows: "so far" says what that step (or an earlier one)
    // needed at most; "in step" is the peak of the step alone (Linux resets the high-water mark
    // when asked), the memory held from earlier steps included.
    std::printf("  %-36s %10s     %-42s %s\n", "step", "wall", "", "peak RSS in step / so far");
    std::printf("  %-36s %10.3f s   %-42s %7zu MB\n", "simulate", t_sim, "", sim_rss_mb);
    std::printf("  %-36s %10.3f s   %-42s\n", "write imu/gnss/truth.csv", t_write, "");

    // Parse speed of each reader on its file, then the whole load of the flight file.
    const std::string imu_csv = (scratch / "imu.csv").string();
    const std::string gnss_csv = (scratch / "gnss.csv").string();
    const std::string truth_csv = (scratch / "truth.csv").string();
    char what[128];
    auto parse = [&](const char* name, const std::string& file, auto read) {
      ResetPeakRss();
      const double mb = static_cast<double>(fs::file_size(file)) / 1e6;
      const auto t0 = std::chrono::steady_clock::now();
      const size_t rows = read(file);
      const double s = Seconds(t0);
      std::snprintf(what, sizeof what, "%.0f MB/s (%.1f MB, %zu rows)", mb / s, mb, rows);
      std::printf("  %-36s %10.3f s   %-42s %7.0f / %.0f MB\n", name, s, what, StepPeakRssMb(),
                  PeakRssMb());
    };
    parse("parse imu.csv", imu_csv,
          [](const std::string& f) { return io::ReadImu(f, io::ImuReadOptions{}).samples.size(); });
    parse("parse gnss.csv", gnss_csv,
          [](const std::string& f) { return io::ReadGnss(f, io::GnssReadOptions{}).size(); });
    parse("parse truth.csv", truth_csv, [](const std::string& f) { return io::ReadNav(f).size(); });
    ResetPeakRss();
    t = std::chrono::steady_clock::now();
    io::FlightSetup setup = io::LoadFlightSetup((scratch / "flight.yaml").string());
    const double t_load = Seconds(t);
    const double load_mb =
        static_cast<double>(fs::file_size(imu_csv) + fs::file_size(gnss_csv)) / 1e6;
    std::snprintf(what, sizeof what, "%.0f MB/s of imu+gnss (truth not needed)", load_mb / t_load);
    std::printf("  %-36s %10.3f s   %-42s %7.0f / %.0f MB\n", "load flight.yaml", t_load, what,
                StepPeakRssMb(), PeakRssMb());
    if (args->formulation == "linear") setup.smoother.formulation = SmootherFormulation::kLinear;
    if (args->formulation == "factor_graph")
      setup.smoother.formulation = SmootherFormulation::kFactorGraph;
    if (args->node_interval_s >= 0.0) setup.smoother.node_interval_s = args->node_interval_s;
    Flight& flight = setup.flight;
    const double hours = flight.DurationS() / 3600.0;
    const double flight_mb = static_cast<double>(flight.imu.size() * sizeof(ImuSample) +
                                                 flight.gnss.size() * sizeof(GnssSample)) /
                             1e6;
    std::printf("  %-36s %.2f flight-hours, %zu IMU samples, %zu GNSS epochs: %.1f MB in memory\n",
                "flight", hours, flight.imu.size(), flight.gnss.size(), flight_mb);

    ResetPeakRss();
    t = std::chrono::steady_clock::now();
    const FreeInertialResult fi = RunFreeInertial(flight, Vec3::Zero(), false);
    const double t_mech = Seconds(t);
    std::snprintf(what, sizeof what, "%.2f M samples/s, %.4f s per flight-hour",
                  flight.imu.size() / t_mech / 1e6, t_mech / hours);
    std::printf("  %-36s %10.3f s   %-42s %7.0f / %.0f MB\n", "free-inertial run (mechanization)",
                t_mech, what, StepPeakRssMb(), PeakRssMb());
    (void)fi;
    std::vector<std::unique_ptr<DriftEstimator>> estimators;
    for (const std::string& m : args->methods) {
      std::unique_ptr<DriftEstimator> e;
      try {
        e = MakeEstimator(m, setup);
      } catch (const InputError&) {
        std::printf("  %-36s %10s\n", m.c_str(), "not built");
        continue;
      }
      ResetPeakRss();
      t = std::chrono::steady_clock::now();
      const DriftEstimate d = e->Run(flight);
      const double s = Seconds(t);
      std::snprintf(what, sizeof what, "%.3f s per flight-hour, %.0fx real time", s / hours,
                    hours * 3600.0 / s);
      std::printf("  %-36s %10.3f s   %-42s %7.0f / %.0f MB\n", ("estimate " + m).c_str(), s, what,
                  StepPeakRssMb(), PeakRssMb());
      // Where the time went, for estimators that report it (the smoother: per stage).
      std::string parts;
      for (const auto& [key, value] : d.diagnostics.figures) {
        static const std::set<std::string> kStages = {
            "iterations",   "linearize_s",   "build_s",      "solve_s",
            "covariance_s", "information_s", "initialise_s", "nodes"};
        if (!kStages.count(key)) continue;
        char part[64];
        std::snprintf(part, sizeof part, "%s%s %.3g", parts.empty() ? "" : ", ", key.c_str(),
                      value);
        parts += part;
      }
      if (!parts.empty()) std::printf("  %-36s %s\n", "", parts.c_str());
      estimators.push_back(std::move(e));
    }
    ResetPeakRss();
    t = std::chrono::steady_clock::now();
    const ComparisonResult r = RunComparison(flight, estimators, CompareOptions{});
    const double t_cmp = Seconds(t);
    std::snprintf(what, sizeof what, "%.3f s per flight-hour, %.0fx real time", t_cmp / hours,
                  hours * 3600.0 / t_cmp);
    std::printf("  %-36s %10.3f s   %-42s %7.0f / %.0f MB\n",
                "compare (all of the above + re-runs)", t_cmp, what, StepPeakRssMb(), PeakRssMb());
    std::printf("  %-36s %10.1f MB\n", "peak resident memory", PeakRssMb());
    (void)r;
  });
}

}  // namespace driftlab::cli
