// The relinearisation (Gauss-Newton on the nonlinear problem): on a MEMS-class flight (tens of
// deg/h) one linear solve about the raw gyros is not enough, the iteration converges to within
// 1 deg/h; and the Q = 0 variant fits the same flight with its documented caveat (on the linear
// formulation also when the factor graph, the default, is asked for).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab::solvers {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

TEST(SmootherIteration, ConvergesOnMemsClassDrifts) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);  // 13 minutes, two turns
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 5;
  sc.imu.gyro_drift_deg_per_h = Vec3(20.0, -30.0, 15.0);
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);
  SmootherOptions o = test::SmootherNoiseOf(sc);
  // The relinearisation of the linear formulation about the raw gyros (single shooting). The
  // factor graph starts from the Kalman filter's drift instead, so its first pass is already
  // there: FactorGraphSmoother.MemsFlightInAtMostFiveIterations is its counterpart.
  o.formulation = SmootherFormulation::kLinear;

  SmootherOptions one = o;
  one.max_iterations = 1;
  const SmootherRun single = RunSmoother(flight, one);
  const SmootherRun iterated = RunSmoother(flight, o);
  const Vec3 e1 = (single.drift_b - sim.drift_b) * kToDegH;
  const Vec3 en = (iterated.drift_b - sim.drift_b) * kToDegH;
  std::printf("one linear solve: error [%.3f %.3f %.3f] deg/h\n", e1.x(), e1.y(), e1.z());
  std::printf(
      "iterated (%d relinearisations): error [%.4f %.4f %.4f] deg/h, sigma [%.4f %.4f "
      "%.4f]\n",
      iterated.iterations, en.x(), en.y(), en.z(), iterated.estimate.sigma_b.x() * kToDegH,
      iterated.estimate.sigma_b.y() * kToDegH, iterated.estimate.sigma_b.z() * kToDegH);
  EXPECT_FALSE(single.converged);
  EXPECT_GT(e1.cwiseAbs().maxCoeff(), 1.0);  // the strained first linearisation
  // Stopped unsettled, it is no estimate: the drift it stopped at is only in the note.
  EXPECT_TRUE(single.estimate.drift_b.array().isNaN().all());
  bool said = false;
  for (const std::string& n : single.estimate.diagnostics.notes)
    said |= n.find("The iteration did not settle") == 0;
  EXPECT_TRUE(said);
  ASSERT_TRUE(iterated.converged);
  EXPECT_LE(iterated.iterations, 6);
  EXPECT_LT(en.cwiseAbs().maxCoeff(), 1.0);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(en(i)), 3.0 * iterated.estimate.sigma_b(i) * kToDegH) << "axis " << i;
  // Each relinearisation shrinks the drift update.
  double prev = 1e9;
  for (int it = 1; it <= iterated.iterations; ++it) {
    for (const auto& [k, v] : iterated.estimate.diagnostics.figures) {
      if (k != "drift_update_" + std::to_string(it) + "_deg_per_h") continue;
      EXPECT_LT(v, prev) << k;
      prev = v;
    }
  }
}

// Q = 0: only e_0 and the drifts are unknown. On the 13-minute flight it gets the horizontal
// drifts, and says in its notes that its sigmas leave out the heading random walk.
TEST(SmootherIteration, ZeroProcessNoiseFitsInitialErrorsAndDrifts) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(4);
  sc.imu.rate_hz = 50;
  sc.gnss.rate_hz = 5;
  const sim::SimOutput sim = sim::Simulate(sc, {});
  SmootherOptions o;
  o.process_noise = SmootherProcessNoise::kZero;
  o.accel_bias_states = false;  // the design card's fit: e_0 and the drifts only
  const SmootherRun run = RunSmoother(sim::ToFlight(sim), o);
  const Vec3 err = (run.drift_b - sim.drift_b) * kToDegH;
  const Vec3 sig = run.estimate.sigma_b * kToDegH;
  std::printf("Q = 0: error [%.4f %.4f %.4f] deg/h, sigma [%.4f %.4f %.4f], %d it\n", err.x(),
              err.y(), err.z(), sig.x(), sig.y(), sig.z(), run.iterations);
  ASSERT_TRUE(run.converged);
  EXPECT_LT(std::abs(err.x()), 0.05);
  EXPECT_LT(std::abs(err.y()), 0.05);
  // 2 unknown blocks only: e_0 and the drifts.
  double params = 0.0;
  for (const auto& [k, v] : run.estimate.diagnostics.figures)
    if (k == "parameters") params = v;
  EXPECT_EQ(params, 8.0);
  bool caveat = false, linear_note = false;
  for (const std::string& n : run.estimate.diagnostics.notes) {
    caveat |= n.find("Q = 0") != std::string::npos;
    linear_note |= n.find("ran formulation: linear") != std::string::npos;
  }
  EXPECT_TRUE(caveat);
  // Q = 0 is the linear formulation's model: the default factor graph hands it over, and says so.
  EXPECT_EQ(o.formulation, SmootherFormulation::kFactorGraph);
  EXPECT_TRUE(linear_note);
}

}  // namespace
}  // namespace driftlab::solvers
