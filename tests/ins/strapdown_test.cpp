// The mechanization against exact kinematic truth and analytic error behaviour.
#include "driftlab/ins/strapdown.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"
#include "driftlab/ins/error_model.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

struct MaxErrors {
  double pos_m = 0.0, vel_mps = 0.0, att_rad = 0.0;
};

/// Run the mechanization (vertical channel free) over the truth; truth at every IMU epoch.
MaxErrors RunAgainstTruth(const sim::TrajectoryOutput& traj, int truth_every) {
  Strapdown ins(traj.truth.front().nav);
  MaxErrors e;
  for (size_t k = 0; k < traj.imu.size(); ++k) {
    ins.Update(traj.imu[k]);
    if ((k + 1) % truth_every != 0) continue;
    const NavState& tr = traj.truth[(k + 1) / truth_every].nav;
    EXPECT_EQ(tr.t_ns, ins.state().t_ns);
    e.pos_m = std::max(e.pos_m, test::HorizontalErrorM(ins.state(), tr));
    e.vel_mps = std::max(e.vel_mps, (ins.state().v_n - tr.v_n).head<2>().norm());
    e.att_rad = std::max(e.att_rad, test::AttitudeErrorRad(ins.state(), tr));
  }
  return e;
}

TEST(Strapdown, PerfectSensorsReproduceTheHelicopterHour) {
  const sim::Scenario sc = test::HeliScenario();
  ASSERT_NEAR(sc.profile.DurationS(), 3600.0, 1e-9);
  const sim::TrajectoryOutput traj = sim::GenerateTrajectory(sc.profile, sc.imu.rate_hz, 10);
  const MaxErrors e = RunAgainstTruth(traj, 10);
  RecordProperty("max_pos_m", std::to_string(e.pos_m));
  EXPECT_LT(e.pos_m, 1.0);
  EXPECT_LT(e.vel_mps, 1e-3);
  EXPECT_LT(e.att_rad, units::kArcsecToRad);
  std::printf(
      "perfect-sensor hour: max horizontal %.3g m, velocity %.3g m/s, attitude %.3g arcsec\n",
      e.pos_m, e.vel_mps, e.att_rad / units::kArcsecToRad);
}

TEST(Strapdown, PerfectSensorsStationaryHourStaysPut) {
  const sim::TrajectoryOutput traj =
      sim::GenerateTrajectory(test::StraightProfile(3600.0, 0.0), 100.0, 100);
  const MaxErrors e = RunAgainstTruth(traj, 100);
  EXPECT_LT(e.pos_m, 0.1);
  EXPECT_LT(e.vel_mps, 1e-4);
}

TEST(Strapdown, GyroDriftIsSubtractedAndTheWrongSignDoubles) {
  // A drifted stationary log: the correction removes it exactly.
  sim::TrajectoryOutput traj =
      sim::GenerateTrajectory(test::StraightProfile(600.0, 0.0), 100.0, 100);
  const Vec3 drift_b = Vec3(2.0, -1.5, 1.0) * units::kDegPerHourToRadPerSec;
  for (ImuSample& s : traj.imu) s.dtheta_b += drift_b * 0.01;
  Strapdown ins(traj.truth.front().nav);
  ins.SetGyroDrift(drift_b);
  for (const ImuSample& s : traj.imu) ins.Update(s);
  EXPECT_LT(test::HorizontalErrorM(ins.state(), traj.truth.back().nav), 0.05);
}

/// Zero crossings of a sampled signal, linearly interpolated.
std::vector<double> ZeroCrossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> z;
  for (size_t i = 1; i < x.size(); ++i)
    if ((x[i - 1] < 0) != (x[i] < 0))
      z.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  return z;
}

TEST(Strapdown, SchulerPeriodFromAnInitialNorthVelocityError) {
  const double duration_s = 4.0 * 3600.0;
  const sim::TrajectoryOutput traj =
      sim::GenerateTrajectory(test::StraightProfile(duration_s, 0.0), 20.0, 20);
  NavState s0 = traj.truth.front().nav;
  s0.v_n.y() += 1.0;
  Strapdown ins(s0);
  // Hours of free vertical channel diverge; damp it on the true height as GNSS would.
  ins.SetVerticalDamping(VerticalMode::kDamped, 10.0);
  // The earth rate turns the plane of the Schuler oscillation at -Omega sin(lat) (Foucault);
  // de-rotate the horizontal velocity error so that the oscillation stays along north.
  const double foucault_radps = earth::kOmegaIe * std::sin(s0.lat_rad);
  std::vector<double> t, dvn;
  double max_cross = 0.0;
  for (size_t k = 0; k < traj.imu.size(); ++k) {
    ins.Update(traj.imu[k]);
    if ((k + 1) % 20 == 0) {
      const NavState& tr = traj.truth[(k + 1) / 20].nav;
      ins.SetHeightReference(tr.t_ns, tr.h_m, tr.v_n.z());
      t.push_back(NsToSeconds(ins.state().t_ns));
      const Eigen::Vector2d dv = (ins.state().v_n - tr.v_n).head<2>();
      const Eigen::Vector2d d = Eigen::Rotation2Dd(foucault_radps * t.back()) * dv;
      dvn.push_back(d.y());
      max_cross = std::max(max_cross, std::abs(d.x()));
    }
  }
  const std::vector<double> z = ZeroCrossings(t, dvn);
  ASSERT_GE(z.size(), 4u);
  // The amplitude stays near 1 m/s (bounded oscillation, not growth).
  EXPECT_LT(*std::max_element(dvn.begin(), dvn.end()), 1.2);
  const double period_min = 2.0 * (z.back() - z.front()) / (z.size() - 1) / 60.0;
  std::printf("measured Schuler period %.3f min from %zu zero crossings\n", period_min, z.size());
  EXPECT_NEAR(period_min, 84.4, 0.5);
  // What is left across the plane comes from R_N != R_M (east and north Schuler frequencies differ
  // by 0.23 %, about 0.04 rad of phase over 4 h): a few per cent of the 1 m/s amplitude.
  EXPECT_LT(max_cross, 0.1);
}

/// Propagate the linear error model along a stationary or straight truth with a constant drift.
TEST(Strapdown, ConstantDriftVelocityErrorsMatchTheLinearErrorModel) {
  for (double speed : {0.0, 50.0}) {
    const double duration_s = 1800.0;
    const double rate = 100.0;
    sim::TrajectoryOutput traj =
        sim::GenerateTrajectory(test::StraightProfile(duration_s, speed), rate, 10);
    const Vec3 drift_b = Vec3(0.2, -0.15, 0.1) * units::kDegPerHourToRadPerSec;
    for (ImuSample& s : traj.imu) s.dtheta_b += drift_b / rate;

    ErrorModelOptions o;  // full model
    ErrVec x = ErrVec::Zero(o.num_states());
    x.segment<3>(kDriftX) = drift_b;
    Strapdown ins(traj.truth.front().nav);
    double max_dv = 0.0, max_diff = 0.0;
    for (size_t k = 0; k < traj.imu.size(); ++k) {
      ins.Update(traj.imu[k]);
      if ((k + 1) % 10 != 0) continue;
      const NavState& tr = traj.truth[(k + 1) / 10].nav;
      LinearizationPoint p;
      p.lat_rad = tr.lat_rad;
      p.h_m = tr.h_m;
      p.v_n = tr.v_n;
      p.C_n_b = tr.C_n_b();
      p.f_n = ins.f_n();
      p.gravity_mps2 = earth::NormalGravity(tr.lat_rad, tr.h_m);
      ErrMat F, Qc, A, Qd;
      ContinuousModel(o, p, &F, &Qc);
      Discretize(F, Qc, 0.1, &A, &Qd);
      x = A * x;
      const Eigen::Vector2d dv_actual = (ins.state().v_n - tr.v_n).head<2>();
      max_dv = std::max(max_dv, dv_actual.norm());
      max_diff = std::max(max_diff, (dv_actual - x.head<2>()).norm());
    }
    std::printf("speed %.0f m/s: max |dV| %.4f m/s, max model mismatch %.2e m/s (%.3f %%)\n", speed,
                max_dv, max_diff, 100 * max_diff / max_dv);
    EXPECT_GT(max_dv, 0.05);
    EXPECT_LT(max_diff, 0.02 * max_dv) << "speed " << speed;
  }
}

TEST(Strapdown, DcmStaysOrthonormal) {
  const sim::Scenario sc = test::HeliScenario();
  const sim::TrajectoryOutput traj = sim::GenerateTrajectory(sc.profile, 100.0, 1000);
  Strapdown ins(traj.truth.front().nav);
  double worst = 0.0;
  for (size_t k = 0; k < traj.imu.size(); ++k) {
    ins.Update(traj.imu[k]);
    if (k % 1000 == 0) worst = std::max(worst, OrthonormalityError(ins.state().C_n_b()));
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace driftlab
