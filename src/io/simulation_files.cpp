#include "driftlab/io/simulation_files.h"

#include <cstdio>
#include <string>
#include <vector>

#include "driftlab/core/units.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {

void WriteSimulation(const sim::SimOutput& sim, const std::string& dir) {
  std::vector<ImuSample> imu;
  imu.reserve(sim.imu.size() + 1);
  ImuSample first;
  first.t_ns = sim.initial.t_ns;  // opens the first interval
  imu.push_back(first);
  imu.insert(imu.end(), sim.imu.begin(), sim.imu.end());
  WriteImuIncrements(dir + "/imu.csv", imu);
  WriteGnss(dir + "/gnss.csv", sim.gnss);
  WriteNav(dir + "/truth.csv", sim.truth);

  const Vec3 d = sim.drift_b * units::kRadPerSecToDegPerHour;
  const NavState& s0 = sim.initial;
  const EulerAngles e = s0.euler();
  TextWriter w(dir + "/flight.yaml");
  w.Printf("# Written by driftlab simulate. Paths are relative to this file.");
  w.Printf("name: %s", sim.name.c_str());
  // The flight declares its sensor's true noise (the flight model; issue 12).
  std::string noise;
  char buf[96];
  if (sim.arw_deg_per_sqrt_h > 0.0) {
    std::snprintf(buf, sizeof buf, ", arw_deg_per_sqrt_h: %.9g", sim.arw_deg_per_sqrt_h);
    noise += buf;
  }
  if (sim.vrw_mps_per_sqrt_h > 0.0) {
    std::snprintf(buf, sizeof buf, ", vrw_mps_per_sqrt_h: %.9g", sim.vrw_mps_per_sqrt_h);
    noise += buf;
  }
  w.Printf("imu: {file: imu.csv, format: increments, axes: rfu%s}", noise.c_str());
  std::string arm;
  if (!sim.lever_arm_b_m.isZero()) {
    std::snprintf(buf, sizeof buf, ", lever_arm_b_m: [%.9g, %.9g, %.9g]", sim.lever_arm_b_m.x(),
                  sim.lever_arm_b_m.y(), sim.lever_arm_b_m.z());
    arm = buf;
  }
  w.Printf("gnss: {file: gnss.csv, latency_s: %.6f, sigma_v_mps: %.6f%s}", sim.gnss_latency_s,
           sim.gnss_sigma_v_mps, arm.c_str());
  w.Printf("truth: {file: truth.csv, drift_deg_per_h: [%.9g, %.9g, %.9g]}", d.x(), d.y(), d.z());
  w.Printf("initial: {t_s: %.9f, lat_deg: %.12f, lon_deg: %.12f, h_m: %.6f,", NsToSeconds(s0.t_ns),
           units::RadToDeg(s0.lat_rad), units::RadToDeg(s0.lon_rad), s0.h_m);
  w.Printf("          v_enu_mps: [%.9f, %.9f, %.9f],", s0.v_n.x(), s0.v_n.y(), s0.v_n.z());
  w.Printf("          roll_deg: %.10f, pitch_deg: %.10f, heading_deg: %.10f}",
           units::RadToDeg(e.roll_rad), units::RadToDeg(e.pitch_rad),
           units::RadToDeg(e.heading_rad));
  w.Close();
}

}  // namespace driftlab::io
