// The refinement product: the drift-corrected IMU log reproduces the corrected mechanization
// exactly, and the smoothed trajectory is far closer to the truth than the free-inertial runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/refinement.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

struct Errors {
  double v_rms_mps = 0.0, pos_max_m = 0.0, att_max_deg = 0.0;
};

// Against the truth at the same instants (both at 10 Hz from the same start).
Errors Compare(const std::vector<NavState>& nav, const std::vector<NavState>& truth) {
  Errors e;
  size_t j = 0, n = 0;
  for (const NavState& s : nav) {
    while (j < truth.size() && truth[j].t_ns < s.t_ns) ++j;
    if (j == truth.size()) break;
    if (truth[j].t_ns != s.t_ns) continue;
    e.v_rms_mps += (s.v_n - truth[j].v_n).head<2>().squaredNorm();
    e.pos_max_m = std::max(e.pos_max_m, test::HorizontalErrorM(s, truth[j]));
    e.att_max_deg = std::max(e.att_max_deg, units::RadToDeg(test::AttitudeErrorRad(s, truth[j])));
    ++n;
  }
  e.v_rms_mps = std::sqrt(e.v_rms_mps / std::max<size_t>(n, 1));
  EXPECT_GT(n, truth.size() / 2);
  return e;
}

TEST(SmootherRefinement, CorrectedLogAndSmoothedTrajectory) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);  // 13 minutes, two turns
  sc.imu.rate_hz = 50;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);
  SmootherOptions o = test::SmootherNoiseOf(sc);
  const SmootherRun run = RunSmoother(flight, o);
  ASSERT_TRUE(run.converged);

  // The corrected log run without corrections = the raw log run with the correction.
  const std::vector<ImuSample> imu = CorrectedImu(flight, run.drift_b, run.accel_bias_b);
  ASSERT_EQ(imu.size(), flight.imu.size() + 1);
  EXPECT_EQ(imu.front().t_ns, flight.initial.t_ns);
  EXPECT_EQ(imu.front().dtheta_b.norm(), 0.0);
  const double dt = DtSeconds(flight.imu[0].t_ns, flight.imu[1].t_ns);
  EXPECT_NEAR((imu[2].dtheta_b - flight.imu[1].dtheta_b + run.drift_b * dt).norm(), 0.0, 1e-15);
  Flight corrected = flight;
  corrected.imu.assign(imu.begin() + 1, imu.end());
  const FreeInertialResult a = RunFreeInertial(corrected, Vec3::Zero());
  // The accelerometer correction alone in the log, the gyro correction by the mechanization.
  Flight accel_only = flight;
  const std::vector<ImuSample> imu_a = CorrectedImu(flight, Vec3::Zero(), run.accel_bias_b);
  accel_only.imu.assign(imu_a.begin() + 1, imu_a.end());
  const FreeInertialResult b = RunFreeInertial(accel_only, run.drift_b);
  ASSERT_EQ(a.nav.size(), b.nav.size());
  EXPECT_LT((a.nav.back().v_n - b.nav.back().v_n).norm(), 1e-9);

  // The smoothed trajectory against the truth, beside the free-inertial runs.
  const std::vector<NavState> refined = RefinedTrajectory(flight, run);
  const Errors raw = Compare(RunFreeInertial(flight, Vec3::Zero()).nav, sim.truth);
  const Errors drift_only = Compare(b.nav, sim.truth);
  const Errors smooth = Compare(refined, sim.truth);
  std::printf("vs truth over %.0f s  velocity RMS / position max / attitude max\n",
              flight.DurationS());
  std::printf("  free inertial, raw gyros   %.4f m/s  %8.2f m  %.4f deg\n", raw.v_rms_mps,
              raw.pos_max_m, raw.att_max_deg);
  std::printf("  free inertial, corrected   %.4f m/s  %8.2f m  %.4f deg\n", drift_only.v_rms_mps,
              drift_only.pos_max_m, drift_only.att_max_deg);
  std::printf("  smoothed (refine)          %.4f m/s  %8.2f m  %.4f deg\n", smooth.v_rms_mps,
              smooth.pos_max_m, smooth.att_max_deg);
  // The smoothed velocity is GNSS-level (0.05 m/s noise at 10 Hz, smoothed), the attitude at
  // the level the ARW allows, and every figure beats the runs without the smoothed errors.
  EXPECT_LT(smooth.v_rms_mps, 0.01);
  EXPECT_LT(smooth.att_max_deg, 0.01);
  EXPECT_LT(smooth.pos_max_m, 3.0);
  EXPECT_LT(smooth.v_rms_mps, 0.5 * drift_only.v_rms_mps);
  EXPECT_LT(smooth.pos_max_m, drift_only.pos_max_m);
  EXPECT_LT(drift_only.v_rms_mps, 0.1 * raw.v_rms_mps);
  EXPECT_EQ(refined.front().t_ns, flight.initial.t_ns);
}

}  // namespace
}  // namespace driftlab::solvers
