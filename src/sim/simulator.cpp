#include "driftlab/sim/simulator.h"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"

namespace driftlab::sim {

SimOutput Simulate(const Scenario& sc, const SimulateOptions& opt) {
  const TimeNs imu_dt_ns = SecondsToNs(1.0 / sc.imu.rate_hz);
  const TimeNs gnss_dt_ns = SecondsToNs(1.0 / sc.gnss.rate_hz);
  if (gnss_dt_ns % imu_dt_ns != 0)
    throw std::invalid_argument("the GNSS period must be a whole number of IMU periods");
  const int gnss_every = static_cast<int>(gnss_dt_ns / imu_dt_ns);
  const TimeNs truth_dt_ns = SecondsToNs(1.0 / sc.truth_rate_hz);
  if (!opt.truth_at_imu_rate && truth_dt_ns % imu_dt_ns != 0)
    throw std::invalid_argument("the truth period must be a whole number of IMU periods");
  const int truth_every = opt.truth_at_imu_rate ? 1 : static_cast<int>(truth_dt_ns / imu_dt_ns);
  // GNSS needs the truth at its epochs: generate at the gcd of both decimations.
  int keep = std::gcd(truth_every, gnss_every);

  TrajectoryOutput traj = GenerateTrajectory(sc.profile, sc.imu.rate_hz, keep);

  SimOutput out;
  out.name = sc.name;
  out.initial = traj.truth.front().nav;
  out.gnss_latency_s = sc.gnss.latency_s;
  out.gnss_sigma_v_mps = sc.gnss.sigma_v_mps;
  out.lever_arm_b_m = sc.gnss.lever_arm_b_m;
  if (!opt.perfect_sensors) {
    out.arw_deg_per_sqrt_h = sc.imu.arw_deg_per_sqrt_h;
    out.vrw_mps_per_sqrt_h = sc.imu.vrw_mps_per_sqrt_h;
  }
  out.drift_b = sc.imu.gyro_drift_deg_per_h * units::kDegPerHourToRadPerSec;

  std::mt19937_64 rng(opt.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double dt = NsToSeconds(imu_dt_ns);

  // IMU errors.
  out.imu = std::move(traj.imu);
  if (!opt.perfect_sensors) {
    const double arw = sc.imu.arw_deg_per_sqrt_h * units::kDegPerSqrtHourToRadPerSqrtSec;
    const double vrw = sc.imu.vrw_mps_per_sqrt_h * units::kMpsPerSqrtHourToMpsPerSqrtSec;
    const double bi = sc.imu.gyro_bias_instability_deg_per_h * units::kDegPerHourToRadPerSec;
    const double phi = std::exp(-dt / sc.imu.gyro_bias_tau_s);
    const double bi_drive = bi * std::sqrt(1.0 - phi * phi);
    Vec3 gm = Vec3::Zero();
    if (bi > 0.0) gm = bi * Vec3(n01(rng), n01(rng), n01(rng));
    const Vec3 sg = Vec3::Ones() + sc.imu.gyro_scale_factor_ppm * 1e-6;
    const Vec3 sa = Vec3::Ones() + sc.imu.accel_scale_factor_ppm * 1e-6;
    for (ImuSample& s : out.imu) {
      const Vec3 ng(n01(rng), n01(rng), n01(rng));
      const Vec3 na(n01(rng), n01(rng), n01(rng));
      s.dtheta_b = sg.cwiseProduct(s.dtheta_b) + (out.drift_b + gm) * dt + arw * std::sqrt(dt) * ng;
      s.dvel_b = sa.cwiseProduct(s.dvel_b) + sc.imu.accel_bias_mps2 * dt + vrw * std::sqrt(dt) * na;
      if (bi > 0.0) gm = phi * gm + bi_drive * Vec3(n01(rng), n01(rng), n01(rng));
    }
  }

  // Truth and GNSS at their epochs.
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int truth_stride = truth_every / keep;
  const int gnss_stride = gnss_every / keep;
  for (size_t i = 0; i < traj.truth.size(); ++i) {
    const NavState& tr = traj.truth[i].nav;
    if (i % truth_stride == 0) out.truth.push_back(tr);
    if (i == 0 || i % gnss_stride != 0) continue;
    const double t_s = NsToSeconds(tr.t_ns);
    bool in_outage = false;
    for (const Outage& o : sc.gnss.outages)
      if (t_s >= o.start_s && t_s < o.start_s + o.duration_s) in_outage = true;
    // Draw the noise even in outages so that outages do not change the other epochs' noise.
    const Vec3 nv(n01(rng), n01(rng), n01(rng));
    const Vec3 np(n01(rng), n01(rng), n01(rng));
    const bool outlier = u01(rng) < sc.gnss.outlier_fraction;
    const double dir = 2.0 * units::kPi * u01(rng);
    if (in_outage) continue;
    GnssSample g;
    g.t_ns = tr.t_ns;
    g.t_log_ns = tr.t_ns + SecondsToNs(sc.gnss.latency_s);
    g.v_n = tr.v_n + sc.gnss.sigma_v_mps * nv;
    if (!sc.gnss.lever_arm_b_m.isZero()) {
      // The antenna's velocity and height: v + C_n_b (w_nb_b x l), h + (C_n_b l)_U.
      const Mat3 C_n_b = tr.C_n_b();
      const Vec3 w_in_n =
          earth::EarthRateN(tr.lat_rad) + earth::TransportRateN(tr.v_n, tr.lat_rad, tr.h_m);
      const Vec3 w_nb_b = traj.truth[i].w_ib_b - C_n_b.transpose() * w_in_n;
      g.v_n += C_n_b * w_nb_b.cross(sc.gnss.lever_arm_b_m);
    }
    if (outlier) g.v_n += sc.gnss.outlier_mps * Vec3(std::sin(dir), std::cos(dir), 0.0);
    // The antenna's position: the IMU's plus C_n_b l (ENU), and the position noise.
    const earth::Radii R = earth::RadiiAt(tr.lat_rad);
    const Vec3 d_n = tr.C_n_b() * sc.gnss.lever_arm_b_m + sc.gnss.sigma_pos_m * np;
    g.lat_rad = tr.lat_rad + d_n.y() / (R.R_M + tr.h_m);
    g.lon_rad = tr.lon_rad + d_n.x() / ((R.R_N + tr.h_m) * std::cos(tr.lat_rad));
    g.h_m = tr.h_m + d_n.z();
    g.sigma_v_mps = sc.gnss.sigma_v_mps;
    g.sigma_pos_m = sc.gnss.sigma_pos_m;
    out.gnss.push_back(g);
  }
  return out;
}

Flight ToFlight(const SimOutput& sim) {
  Flight f;
  f.name = sim.name;
  f.imu = sim.imu;
  f.gnss = sim.gnss;
  f.truth = sim.truth;
  f.truth_drift_b = sim.drift_b;
  f.initial = sim.initial;
  f.gnss_latency_s = sim.gnss_latency_s;
  f.model.lever_arm_b_m = sim.lever_arm_b_m;
  if (sim.arw_deg_per_sqrt_h > 0.0) {
    f.model.arw_deg_per_sqrt_h = sim.arw_deg_per_sqrt_h;
    f.model.entries.push_back({"imu.arw_deg_per_sqrt_h", sim.arw_deg_per_sqrt_h, "imu"});
  }
  if (sim.vrw_mps_per_sqrt_h > 0.0) {
    f.model.vrw_mps_per_sqrt_h = sim.vrw_mps_per_sqrt_h;
    f.model.entries.push_back({"imu.vrw_mps_per_sqrt_h", sim.vrw_mps_per_sqrt_h, "imu"});
  }
  return f;
}

}  // namespace driftlab::sim
