#include <chrono>
#include <cstdio>
#include <string>

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/harness/verdict.h"
#include "driftlab/io/drift_io.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/output_dir.h"
#include "estimator_factory.h"
#include "summary_json.h"

namespace driftlab::cli {

void AddEstimateCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("estimate", "Estimate the gyro drifts of a flight with one method");
  struct Args {
    std::string flight, out, method = "kalman";
    bool smooth = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FLIGHT", args->flight, "flight YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--method", args->method, "kalman | compensation | smoother")
      ->capture_default_str();
  cmd->add_flag("--smooth", args->smooth, "kalman: also run the RTS backward pass (kalman_rts)");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->callback([args]() {
    const io::FlightSetup setup = io::LoadFlightSetup(args->flight);
    const Flight& flight = setup.flight;
    for (const std::string& w : flight.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& n : flight.model.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
    std::vector<std::string> methods = {args->method};
    if (args->smooth) {
      if (args->method != "kalman") throw InputError("--smooth", "only applies to --method kalman");
      methods.push_back("kalman_rts");
    }
    io::OutputDir dir(args->out, "estimate", flight.input_files);
    Json summary;
    summary["flight"] = flight.name;
    summary["duration_s"] = flight.DurationS();
    summary["model"] = ModelJson(flight.model);
    summary["gnss"] = GnssJson(flight);
    summary["stationary"] = StationaryJson(flight);
    Json jm;
    for (const std::string& m : methods) {
      auto est = MakeEstimator(m, setup);
      std::fprintf(stderr, "estimate: %s on %s (%.0f s of flight)...\n", m.c_str(),
                   flight.name.c_str(), flight.DurationS());
      const auto t0 = std::chrono::steady_clock::now();
      DriftEstimate e = est->Run(flight);
      const std::string failure = NumericalFailure(e);
      if (!failure.empty()) throw std::runtime_error(m + ": " + failure + "; nothing was written");
      e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      io::WriteDriftHistory(dir.File(m == methods.front() ? "drift.csv" : "drift_" + m + ".csv"),
                            e.history);
      // The verdict from the method's own statistics (no held-out validation here: `compare`).
      const Verdict v = JudgeEstimate(e, flight, nullptr, nullptr);
      if (v.level == VerdictLevel::kFailed) e.drift_b = e.sigma_b = Vec3::Constant(kNaN);
      jm[m] = EstimateJson(e, flight);
      jm[m]["verdict"] = VerdictName(v.level);
      jm[m]["verdict_reasons"] = v.reasons;
      const Vec3 d = e.drift_b * units::kRadPerSecToDegPerHour;
      const Vec3 s = e.sigma_b * units::kRadPerSecToDegPerHour;
      std::printf(
          "%-13s drift [deg/h]  x %9.4f +/- %.4f   y %9.4f +/- %.4f   z %9.4f +/- %.4f   (%.2f "
          "s)\n",
          m.c_str(), d.x(), s.x(), d.y(), s.y(), d.z(), s.z(), e.wall_s);
      std::printf("%-13s verdict: %s\n", "", VerdictName(v.level));
      for (const std::string& why : v.reasons) std::printf("%-13s   %s\n", "", why.c_str());
      if (flight.truth_drift_b) {
        const Vec3 err = (e.drift_b - *flight.truth_drift_b) * units::kRadPerSecToDegPerHour;
        std::printf("%-13s error vs truth  x %9.4f            y %9.4f            z %9.4f\n", "",
                    err.x(), err.y(), err.z());
      }
    }
    summary["methods"] = jm;
    WriteJson(dir.File("summary.json"), summary);
    dir.Commit();
    std::printf("results in %s/ (drift.csv, summary.json)\n", args->out.c_str());
  });
}

}  // namespace driftlab::cli
