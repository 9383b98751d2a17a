// The `smoother:` section: every key in human units, strict (unknown keys and bad enums are
// reported together, with their paths), range checks in Validate, and the conversion to the
// error model the smoother linearises with.
#include "driftlab/estimators/smoother_options.h"

#include <gtest/gtest.h>

#include <memory>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/solvers/smoother_estimator.h"
#include "test_util.h"

namespace driftlab {
namespace {

SmootherOptions Load(const std::string& yaml, std::string* errors = nullptr) {
  if (!errors) return test::LoadOptionsSection(yaml, "smoother", &io::LoadSmootherOptions);
  try {
    return test::LoadOptionsSection(yaml, "smoother", &io::LoadSmootherOptions);
  } catch (const InputError& e) {
    *errors = e.what();
  }
  return SmootherOptions{};
}

TEST(SmootherOptions, ReadsEveryKey) {
  const SmootherOptions o = Load(
      "{model: paper, projection: heading_only, accel_bias_states: true, process_noise: zero,"
      " arw_deg_per_sqrt_h: 0.1, vrw_mps_per_sqrt_h: 0.2, propagation_interval_s: 0.05,"
      " max_prediction_gap_s: 2.0, prior_velocity_sigma_mps: 0.3, prior_tilt_sigma_deg: 0.4,"
      " prior_heading_sigma_deg: 0.6, prior_drift_sigma_deg_per_h: 10, "
      " prior_accel_bias_sigma_mps2: 0.01, robust_loss: cauchy, robust_loss_scale: 2.5,"
      " max_iterations: 4, drift_tolerance_deg_per_h: 0.01, step_tolerance_sigma: 0.1,"
      " max_attitude_step_deg: 3, covariance: ceres,"
      " solver: {max_num_iterations: 20, function_tolerance: 1e-8, gradient_tolerance: 1e-12,"
      " parameter_tolerance: 1e-10, initial_trust_region_radius: 1e6, num_threads: 2}}");
  EXPECT_EQ(o.model, ErrorModelKind::kPaper);
  EXPECT_EQ(o.projection, DriftProjection::kHeadingOnly);
  EXPECT_TRUE(o.accel_bias_states);
  EXPECT_EQ(o.process_noise, SmootherProcessNoise::kZero);
  EXPECT_EQ(o.robust_loss, SmootherRobustLoss::kCauchy);
  EXPECT_EQ(o.covariance, SmootherCovariance::kCeres);
  EXPECT_DOUBLE_EQ(o.robust_loss_scale, 2.5);
  EXPECT_EQ(o.max_iterations, 4);
  EXPECT_DOUBLE_EQ(o.max_attitude_step_deg, 3.0);
  EXPECT_EQ(o.solver.max_num_iterations, 20);
  EXPECT_EQ(o.solver.num_threads, 2);
  EXPECT_DOUBLE_EQ(o.solver.initial_trust_region_radius, 1e6);
  std::string why;
  EXPECT_TRUE(o.Validate(&why)) << why;

  // Human units become SI once; Q = 0 carries no noise; the prior follows the sigmas.
  const ErrorModelOptions m = o.ErrorModel();
  EXPECT_EQ(m.num_states(), kMaxStates);
  EXPECT_EQ(m.arw_rad_per_sqrt_s, 0.0);
  SmootherOptions q = o;
  q.process_noise = SmootherProcessNoise::kFromImu;
  EXPECT_NEAR(q.ErrorModel().arw_rad_per_sqrt_s, 0.1 * units::kDegToRad / 60.0, 1e-15);
  EXPECT_NEAR(q.ErrorModel().vrw_mps_per_sqrt_s, 0.2 / 60.0, 1e-15);
  const solvers::SmootherPrior p = solvers::MakePrior(o);
  ASSERT_EQ(p.sigma.size(), kMaxStates);
  EXPECT_NEAR(p.sigma(kPhiU), units::DegToRad(0.6), 1e-15);
  EXPECT_NEAR(p.sigma(kDriftZ), units::DegPerHourToRadPerSec(10.0), 1e-18);
  EXPECT_DOUBLE_EQ(p.sigma(kAccelBiasY), 0.01);
}

TEST(SmootherOptions, ReadsTheFactorGraphKeys) {
  const SmootherOptions o =
      Load("{formulation: factor_graph, node_interval_s: 1.0, use_gnss_position: true}");
  EXPECT_EQ(o.formulation, SmootherFormulation::kFactorGraph);
  EXPECT_DOUBLE_EQ(o.node_interval_s, 1.0);
  EXPECT_TRUE(o.use_gnss_position);
  EXPECT_EQ(Load("{formulation: linear}").formulation, SmootherFormulation::kLinear);
  std::string errors;
  Load("{formulation: graph, node_interval_s: -1}", &errors);
  for (const char* what :
       {"smoother.formulation", "factor_graph|linear", "smoother.node_interval_s"})
    EXPECT_NE(errors.find(what), std::string::npos) << what << "\n" << errors;
  SmootherOptions bad;
  bad.node_interval_s = -1.0;
  std::string why;
  EXPECT_FALSE(bad.Validate(&why));
  EXPECT_NE(why.find("node_interval_s"), std::string::npos);
}

TEST(SmootherOptions, DefaultsAreValidAndAnEmptySectionKeepsThem) {
  const SmootherOptions o = Load("{}");
  std::string why;
  EXPECT_TRUE(o.Validate(&why)) << why;
  EXPECT_EQ(o.process_noise, SmootherProcessNoise::kFromImu);
  EXPECT_EQ(o.robust_loss, SmootherRobustLoss::kHuber);
  EXPECT_EQ(o.covariance, SmootherCovariance::kElimination);
  EXPECT_EQ(o.prior_drift_sigma_deg_per_h, 0.0);  // no drift prior unless asked
}

TEST(SmootherOptions, UnknownKeysAndBadEnumsAreAllReported) {
  std::string errors;
  Load("{robust_loss: tukey, process_noise: some, arw_deg_per_h: 0.1, solver: {threads: 2}}",
       &errors);
  for (const char* what : {"smoother.robust_loss", "huber|cauchy|none", "smoother.process_noise",
                           "from_imu|zero", "smoother.arw_deg_per_h", "smoother.solver.threads"})
    EXPECT_NE(errors.find(what), std::string::npos) << what << "\n" << errors;
}

TEST(SmootherOptions, ValidateRejectsBadRanges) {
  std::string why;
  SmootherOptions o;
  o.arw_deg_per_sqrt_h = 0.0;  // Q from the IMU needs its noise
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("arw_deg_per_sqrt_h"), std::string::npos);
  o.process_noise = SmootherProcessNoise::kZero;  // ... Q = 0 does not
  EXPECT_TRUE(o.Validate(&why)) << why;
  o = SmootherOptions();
  o.prior_tilt_sigma_deg = -1.0;
  EXPECT_FALSE(o.Validate(&why));
  o = SmootherOptions();
  o.max_iterations = 0;
  EXPECT_FALSE(o.Validate(&why));
  o = SmootherOptions();
  o.robust_loss_scale = 0.0;
  EXPECT_FALSE(o.Validate(&why));
  o.robust_loss = SmootherRobustLoss::kNone;  // the scale is unused then
  EXPECT_TRUE(o.Validate(&why)) << why;
  o = SmootherOptions();
  o.solver.num_threads = 0;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("num_threads"), std::string::npos);
}

}  // namespace
}  // namespace driftlab
