// `driftlab refine FLIGHT.yaml --out DIR`: the post-mission refinement with the batch smoother:
// the drift-corrected IMU log (canonical imu.csv) and the smoothed trajectory (nav.csv), with
// the estimate itself (drift.csv, summary.json).
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "driftlab/core/units.h"
#include "driftlab/io/drift_io.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/output_dir.h"
#include "summary_json.h"

#if DRIFTLAB_HAVE_SOLVERS
#include "driftlab/solvers/refinement.h"
#include "driftlab/solvers/smoother_estimator.h"
#endif

namespace driftlab::cli {

void AddRefineCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "refine",
      "Post-mission refinement with the batch smoother: drift-corrected imu.csv and the smoothed "
      "trajectory nav.csv");
  struct Args {
    std::string flight, out;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FLIGHT", args->flight, "flight YAML (its smoother: section applies)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->callback([args]() {
#if DRIFTLAB_HAVE_SOLVERS
    const io::FlightSetup setup = io::LoadFlightSetup(args->flight);
    const Flight& flight = setup.flight;
    io::OutputDir dir(args->out, "refine", flight.input_files);
    std::fprintf(stderr, "refine: smoother on %s (%.0f s of flight)...\n", flight.name.c_str(),
                 flight.DurationS());
    const auto t0 = std::chrono::steady_clock::now();
    solvers::SmootherRun run = solvers::RunSmoother(flight, setup.smoother);
    // The product is the log with the correction removed: a smoother that gave no estimate (it
    // failed, diverged or did not settle) has no correction to remove, only where it stopped.
    if (!HasEstimate(run.estimate)) {
      std::fprintf(stderr, "%s\n", run.estimate.summary.c_str());
      for (const std::string& n : run.estimate.diagnostics.notes)
        std::fprintf(stderr, "  %s\n", n.c_str());
      throw std::runtime_error(
          "refine: the smoother gave no estimate (see above), so there is no drift to remove: "
          "nothing was written");
    }
    const std::vector<ImuSample> imu = solvers::CorrectedImu(flight, run.drift_b, run.accel_bias_b);
    const std::vector<NavState> nav = solvers::RefinedTrajectory(flight, run);
    run.estimate.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    io::WriteImuIncrements(dir.File("imu.csv"), imu);
    io::WriteNav(dir.File("nav.csv"), nav);
    io::WriteDriftHistory(dir.File("drift.csv"), run.estimate.history);
    Json summary;
    summary["flight"] = flight.name;
    summary["duration_s"] = flight.DurationS();
    summary["model"] = ModelJson(flight.model);
    summary["gnss"] = GnssJson(flight);
    summary["stationary"] = StationaryJson(flight);
    Json jm;
    jm["smoother"] = EstimateJson(run.estimate, flight);
    summary["methods"] = jm;
    // What imu.csv has removed: finite even where an axis is reported as not determined.
    summary["refine"] = {
        {"gyro_correction_deg_per_h",
         {run.drift_b.x() * units::kRadPerSecToDegPerHour,
          run.drift_b.y() * units::kRadPerSecToDegPerHour,
          run.drift_b.z() * units::kRadPerSecToDegPerHour}},
        {"accel_correction_mps2", {run.accel_bias_b.x(), run.accel_bias_b.y(), 0.0}},
        {"initial_attitude_correction_deg",
         {units::RadToDeg(run.estimate.initial_phi_n.x()),
          units::RadToDeg(run.estimate.initial_phi_n.y()),
          units::RadToDeg(run.estimate.initial_phi_n.z())}},
        {"initial_velocity_correction_mps",
         {run.estimate.initial_dv_n.x(), run.estimate.initial_dv_n.y()}},
        {"converged", run.converged},
        {"iterations", run.iterations},
        {"imu_rows", imu.size()},
        {"nav_rows", nav.size()}};
    WriteJson(dir.File("summary.json"), summary);
    dir.Commit();

    std::printf("%s", run.estimate.summary.c_str());
    std::printf(
        "refined in %.2f s: %s/ (imu.csv with the gyro correction removed, nav.csv, "
        "drift.csv, summary.json)\n",
        run.estimate.wall_s, args->out.c_str());
#else
    throw InputError("refine", "this build has no solvers (Ceres) target: refine is unavailable");
#endif
  });
}

}  // namespace driftlab::cli
