#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/output_dir.h"
#include "driftlab/io/text_writer.h"
#include "driftlab/io/velocity_error_io.h"

namespace driftlab::cli {

void AddInsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "ins", "Run the free-inertial SINS and write nav.csv and velocity_error.csv");
  struct Args {
    std::string flight, out;
    std::vector<double> drift;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FLIGHT", args->flight, "flight YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--drift-deg-per-h", args->drift, "gyro correction X,Y,Z in deg/h (subtracted)")
      ->delimiter(',')
      ->expected(3);
  cmd->callback([args]() {
    // Checked before the flight is loaded: a bad number costs nothing.
    for (double x : args->drift)
      if (!(std::abs(x) <= units::kMaxDriftDegPerH))
        throw InputError(
            "--drift-deg-per-h",
            "expected three finite numbers in [-1e5, 1e5] deg/h, got " + std::to_string(x));
    const auto t0 = std::chrono::steady_clock::now();
    const Flight flight = io::LoadFlight(args->flight);
    for (const std::string& w : flight.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    io::OutputDir dir(args->out, "ins", flight.input_files);
    const auto t1 = std::chrono::steady_clock::now();
    Vec3 drift_b = Vec3::Zero();
    if (!args->drift.empty()) {
      if (args->drift.size() != 3) throw InputError("--drift-deg-per-h", "expected X,Y,Z");
      drift_b =
          Vec3(args->drift[0], args->drift[1], args->drift[2]) * units::kDegPerHourToRadPerSec;
    }
    const FreeInertialResult r = RunFreeInertial(flight, drift_b);
    const auto t2 = std::chrono::steady_clock::now();

    io::WriteNav(dir.File("nav.csv"), r.nav);
    io::WriteVelocityError(dir.File("velocity_error.csv"), r.velocity_error);
    nlohmann::ordered_json j;
    j["flight"] = flight.name;
    j["duration_s"] = flight.DurationS();
    j["drift_correction_deg_per_h"] = {args->drift.empty() ? 0.0 : args->drift[0],
                                       args->drift.empty() ? 0.0 : args->drift[1],
                                       args->drift.empty() ? 0.0 : args->drift[2]};
    j["velocity_error"] = {{"rms_e_mps", r.stats.rms_e_mps},
                           {"rms_n_mps", r.stats.rms_n_mps},
                           {"max_e_mps", r.stats.max_e_mps},
                           {"max_n_mps", r.stats.max_n_mps}};
    j["wall_s"] = {{"load", std::chrono::duration<double>(t1 - t0).count()},
                   {"mechanization", std::chrono::duration<double>(t2 - t1).count()}};
    io::TextWriter w(dir.File("summary.json"));
    w.Line(j.dump(2));
    w.Close();
    dir.Commit();
    std::printf("free-inertial %s: %.1f s, %zu IMU records, %zu GNSS epochs\n", flight.name.c_str(),
                flight.DurationS(), flight.imu.size(), flight.gnss.size());
    std::printf("  velocity error INS-GNSS  east: RMS %.4f m/s, max %.4f m/s\n", r.stats.rms_e_mps,
                r.stats.max_e_mps);
    std::printf("                           north: RMS %.4f m/s, max %.4f m/s\n", r.stats.rms_n_mps,
                r.stats.max_n_mps);
    std::printf("  load %.2f s, mechanization %.2f s\n",
                std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count());
    std::printf("results in %s/ (nav.csv, velocity_error.csv, summary.json)\n", args->out.c_str());
  });
}

}  // namespace driftlab::cli
