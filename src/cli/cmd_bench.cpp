// driftlab bench: reproducible speed and memory figures on a generated flight.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <string>

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/harness/compare.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/io/method_options.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/sim/simulator.h"
#include "estimator_factory.h"

namespace driftlab::cli {
namespace {

double Seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kB on Linux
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
    auto t = std::chrono::steady_clock::now();
    const sim::SimOutput sim = sim::Simulate(sc, {});
    const double t_sim = Seconds(t);
    io::FlightSetup setup;
    setup.flight = sim::ToFlight(sim);
    setup.kalman = io::KalmanOptionsFor(setup.flight.model);
    setup.smoother = io::SmootherOptionsFor(setup.flight.model);
    if (args->formulation == "linear") setup.smoother.formulation = SmootherFormulation::kLinear;
    if (args->formulation == "factor_graph")
      setup.smoother.formulation = SmootherFormulation::kFactorGraph;
    if (args->node_interval_s >= 0.0) setup.smoother.node_interval_s = args->node_interval_s;
    Flight& flight = setup.flight;
    const double hours = flight.DurationS() / 3600.0;

    std::printf(
        "driftlab bench: %s, %.2f flight-hours, %zu IMU samples (%.0f Hz), %zu GNSS epochs\n",
        sc.name.c_str(), hours, flight.imu.size(), sc.imu.rate_hz, flight.gnss.size());
    // The peak resident memory only grows: the figure after each step says what that step
    // (or an earlier one) needed at most.
    std::printf("  %-36s %10s     %-42s %s\n", "step", "wall", "", "peak RSS so far");
    std::printf("  %-36s %10.3f s   %-42s %7.0f MB\n", "simulate", t_sim, "", PeakRssMb());
    t = std::chrono::steady_clock::now();
    const FreeInertialResult fi = RunFreeInertial(flight, Vec3::Zero(), false);
    const double t_mech = Seconds(t);
    char what[128];
    std::snprintf(what, sizeof what, "%.2f M samples/s, %.4f s per flight-hour",
                  flight.imu.size() / t_mech / 1e6, t_mech / hours);
    std::printf("  %-36s %10.3f s   %-42s %7.0f MB\n", "free-inertial run (mechanization)", t_mech,
                what, PeakRssMb());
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
      t = std::chrono::steady_clock::now();
      const DriftEstimate d = e->Run(flight);
      const double s = Seconds(t);
      std::snprintf(what, sizeof what, "%.3f s per flight-hour, %.0fx real time", s / hours,
                    hours * 3600.0 / s);
      std::printf("  %-36s %10.3f s   %-42s %7.0f MB\n", ("estimate " + m).c_str(), s, what,
                  PeakRssMb());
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
    t = std::chrono::steady_clock::now();
    const ComparisonResult r = RunComparison(flight, estimators, CompareOptions{});
    const double t_cmp = Seconds(t);
    std::snprintf(what, sizeof what, "%.3f s per flight-hour, %.0fx real time", t_cmp / hours,
                  hours * 3600.0 / t_cmp);
    std::printf("  %-36s %10.3f s   %-42s %7.0f MB\n", "compare (all of the above + re-runs)",
                t_cmp, what, PeakRssMb());
    std::printf("  %-36s %10.1f MB\n", "peak resident memory", PeakRssMb());
    (void)r;
  });
}

}  // namespace driftlab::cli
