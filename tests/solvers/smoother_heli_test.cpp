// The smoother on the 60-minute helicopter flight (the paper's setting) and on the same flight
// flown straight and level: accuracy against the simulated truth within 3 sigma, and what the
// turns buy (sigmas, the observability report's weakest direction).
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

struct HeliRun {
  Vec3 truth_b;
  SmootherRun run;
};

SmootherOptions HeliOptions(const sim::Scenario& sc) {
  SmootherOptions o = test::SmootherNoiseOf(sc);
  o.prior_heading_sigma_deg = 0.5;  // an initial heading from GNSS track or a compass
  // ceres::Covariance for the reported sigmas, so the block elimination (computed beside it,
  // the default elsewhere) is checked against it below.
  o.covariance = SmootherCovariance::kCeres;
  return o;
}

HeliRun RunHeli(const sim::Scenario& sc) {
  const sim::SimOutput sim = sim::Simulate(sc, {});
  HeliRun r;
  r.truth_b = sim.drift_b;
  r.run = RunSmoother(sim::ToFlight(sim), HeliOptions(sc));
  return r;
}

void Print(const char* what, const HeliRun& r) {
  const DriftEstimate& e = r.run.estimate;
  const Vec3 d = e.drift_b * kToDegH, s = e.sigma_b * kToDegH,
             err = (e.drift_b - r.truth_b) * kToDegH;
  std::printf(
      "%s: %d iteration(s)%s, %.1f s\n  drift [%.4f %.4f %.4f] deg/h, error [%.4f %.4f "
      "%.4f], sigma [%.4f %.4f %.4f], error/sigma [%.2f %.2f %.2f]\n",
      what, r.run.iterations, r.run.converged ? "" : " (NOT converged)", e.wall_s, d.x(), d.y(),
      d.z(), err.x(), err.y(), err.z(), s.x(), s.y(), s.z(), err.x() / s.x(), err.y() / s.y(),
      err.z() / s.z());
}

class SmootherHeli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::Scenario sc = test::HeliScenario();
    sc.imu.rate_hz = 50;  // the drift signal is the same at 50 Hz; the test runs twice as fast
    turns_ = new HeliRun(RunHeli(sc));
    // The same hour straight and level: every turn and the climb become straight flight of the
    // same duration.
    sim::Scenario st = sc;
    st.profile = test::StraightProfile(sc.profile.DurationS(), sc.profile.speed_mps);
    straight_ = new HeliRun(RunHeli(st));
    Print("60 min with turns", *turns_);
    Print("60 min straight", *straight_);
  }
  static void TearDownTestSuite() {
    delete turns_;
    delete straight_;
  }
  static HeliRun* turns_;
  static HeliRun* straight_;
};
HeliRun* SmootherHeli::turns_ = nullptr;
HeliRun* SmootherHeli::straight_ = nullptr;

TEST_F(SmootherHeli, SixtyMinutesWithTurnsWithinBoundsAndThreeSigma) {
  const DriftEstimate& e = turns_->run.estimate;
  ASSERT_TRUE(turns_->run.converged);
  const Vec3 err = (e.drift_b - turns_->truth_b) * kToDegH;
  const Vec3 sigma = e.sigma_b * kToDegH;
  EXPECT_LT(std::abs(err.x()), 0.05);
  EXPECT_LT(std::abs(err.y()), 0.05);
  EXPECT_LT(std::abs(err.z()), 0.2);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(err(i)), 3.0 * sigma(i)) << "axis " << i;
    // The independent reference: 0.005-0.008 deg/h for this flight with turns.
    EXPECT_GT(sigma(i), 0.002) << "axis " << i;
    EXPECT_LT(sigma(i), 0.015) << "axis " << i;
  }
  // ceres::Covariance and the block elimination of J^T J agree.
  const Eigen::Matrix3d c1 = turns_->run.covariance_c.topLeftCorner<3, 3>();
  const Eigen::Matrix3d c2 = turns_->run.covariance_c_elimination.topLeftCorner<3, 3>();
  EXPECT_LT((c1 - c2).norm() / c1.norm(), 1e-4);
  // The estimate's initial errors: the simulation starts from the exact truth.
  EXPECT_LT(units::RadToDeg(e.initial_phi_n.norm()), 0.05);
  EXPECT_LT(e.initial_dv_n.norm(), 0.05);
  EXPECT_EQ(e.method, "smoother");
  EXPECT_EQ(e.diagnostics.gnss_epochs, 36000);
}

TEST_F(SmootherHeli, StraightAndLevelHasAboutTenTimesTheSigmasAndSaysWhy) {
  const DriftEstimate& t = turns_->run.estimate;
  const DriftEstimate& s = straight_->run.estimate;
  ASSERT_TRUE(straight_->run.converged);
  const Vec3 ratio = s.sigma_b.cwiseQuotient(t.sigma_b);
  std::printf("sigma straight / turns: x %.1f y %.1f z %.1f\n", ratio.x(), ratio.y(), ratio.z());
  // Every axis loses, the heading-confounded ones by an order of magnitude.
  for (int i = 0; i < 3; ++i) EXPECT_GT(ratio(i), 2.0) << "axis " << i;
  EXPECT_GT(ratio.maxCoeff(), 8.0);
  EXPECT_GT(std::cbrt(ratio.prod()), 4.0);
  // Still honest: within 3 sigma.
  const Vec3 err = s.drift_b - straight_->truth_b;
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(err(i)), 3.0 * s.sigma_b(i)) << "axis " << i;

  // The report names the weakest direction and says why. Flying north, only the along-track
  // drift (body y, seen through the tilt it builds) stays well determined; body x (east) is
  // confounded with the heading error and the vertical drift is not excited.
  const DriftObservability& os = straight_->run.observability;
  const DriftObservability& ot = turns_->run.observability;
  EXPECT_GT(std::abs(os.directions[0].axis_b.y()), 0.9);
  EXPECT_EQ(os.directions[1].status, DriftDirection::Status::kWeak);
  EXPECT_EQ(os.directions[2].status, DriftDirection::Status::kWeak);
  EXPECT_LT(std::abs(os.directions[1].axis_b.y()) + std::abs(os.directions[2].axis_b.y()), 0.5);
  EXPECT_GT(os.directions[2].sigma_radps, 8.0 * ot.directions[2].sigma_radps);
  EXPECT_NE(s.summary.find("Weakest direction: " + DescribeBodyDirection(os.directions[2].axis_b)),
            std::string::npos)
      << s.summary;
  EXPECT_NE(s.summary.find("Without turns a heading error"), std::string::npos) << s.summary;
  EXPECT_NE(s.summary.find("this flight has none"), std::string::npos) << s.summary;
  EXPECT_NE(t.summary.find("Weakest direction: body z (up)"), std::string::npos) << t.summary;
  for (const DriftDirection& d : ot.directions) EXPECT_EQ(d.status, DriftDirection::Status::kWell);
  EXPECT_EQ(os.excitation.turns, 0);
  EXPECT_EQ(ot.excitation.turns, 6);
  std::printf("--- straight summary ---\n%s--- turns summary ---\n%s", s.summary.c_str(),
              t.summary.c_str());
}

}  // namespace
}  // namespace driftlab::solvers
