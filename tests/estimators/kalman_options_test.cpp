// The `kalman:` YAML section: every key in human units, strict (unknown keys and bad enums are
// errors), validated, and converted to SI once.
#include "driftlab/estimators/kalman_options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "test_util.h"

namespace driftlab {
namespace {

KalmanOptions Load(const std::string& yaml) {
  return test::LoadOptionsSection(yaml, "kalman", &io::LoadKalmanOptions);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KalmanOptions, DefaultsAreValidAndClosedLoop) {
  const KalmanOptions o = Load("{}");
  std::string why;
  EXPECT_TRUE(o.Validate(&why)) << why;
  EXPECT_EQ(o.mode, KalmanMode::kClosedLoop);
  EXPECT_EQ(o.model, ErrorModelKind::kFull);
  EXPECT_EQ(o.projection, DriftProjection::kFull);
  EXPECT_TRUE(o.accel_bias_states);  // on by default; false is the paper's 8 states
  EXPECT_EQ(o.feedback, KalmanFeedback::kAuto);
  EXPECT_EQ(o.InitialCovariance().rows(), kMaxStates);
  KalmanOptions no_gate;
  no_gate.gate_chi2 = 0.0;
  EXPECT_TRUE(std::isinf(no_gate.GateChi2()));
}

TEST(KalmanOptions, EveryKeyLoadsAndConvertsToSi) {
  const KalmanOptions o = Load(R"(
mode: open_loop
model: paper
projection: heading_only
accel_bias_states: true
propagation_interval_s: 0.5
max_prediction_gap_s: 2.0
gate_chi2: 9.21
history_interval_s: 0.0
drift_sigma_deg_per_h: 10.0
attitude_sigma_deg: 0.2
heading_sigma_deg: 1.0
velocity_sigma_mps: 0.3
accel_bias_sigma_mps2: 0.02
arw_deg_per_sqrt_h: 0.3
vrw_mps_per_sqrt_h: 0.06
drift_rw_deg_per_h_per_sqrt_h: 0.6
accel_bias_rw_mps2_per_sqrt_h: 0.0012
gnss_sigma_v_mps: 0.1
feedback: determined
feedback_heading_sigma_deg: 5.0
feedback_drift_sigma_deg_per_h: 300.0
)");
  EXPECT_EQ(o.mode, KalmanMode::kOpenLoop);
  EXPECT_EQ(o.model, ErrorModelKind::kPaper);
  EXPECT_EQ(o.projection, DriftProjection::kHeadingOnly);
  EXPECT_TRUE(o.accel_bias_states);
  EXPECT_DOUBLE_EQ(o.propagation_interval_s, 0.5);
  EXPECT_DOUBLE_EQ(o.max_prediction_gap_s, 2.0);
  EXPECT_DOUBLE_EQ(o.GateChi2(), 9.21);
  EXPECT_DOUBLE_EQ(o.history_interval_s, 0.0);
  EXPECT_DOUBLE_EQ(o.gnss_sigma_v_mps, 0.1);
  EXPECT_EQ(o.feedback, KalmanFeedback::kDetermined);
  EXPECT_DOUBLE_EQ(o.feedback_heading_sigma_deg, 5.0);
  EXPECT_DOUBLE_EQ(o.feedback_drift_sigma_deg_per_h, 300.0);

  const ErrorModelOptions m = o.ErrorModel();
  EXPECT_EQ(m.kind, ErrorModelKind::kPaper);
  EXPECT_EQ(m.num_states(), kMaxStates);
  // 0.3 deg/sqrt(h) = 0.3 * pi/180 / 60 rad/sqrt(s); 0.06 m/s/sqrt(h) = 0.001 m/s/sqrt(s).
  EXPECT_NEAR(m.arw_rad_per_sqrt_s, 0.3 * units::kDegToRad / 60.0, 1e-15);
  EXPECT_NEAR(m.vrw_mps_per_sqrt_s, 0.001, 1e-15);
  // A drift random walk of 0.6 deg/h/sqrt(h): after one hour sigma = 0.6 deg/h.
  EXPECT_NEAR(m.drift_rw_rad_per_s_sqrt_s * std::sqrt(3600.0), 0.6 * units::kDegPerHourToRadPerSec,
              1e-15);
  EXPECT_NEAR(m.accel_bias_rw_mps2_sqrt_s * std::sqrt(3600.0), 0.0012, 1e-15);

  const ErrMat P = o.InitialCovariance();
  ASSERT_EQ(P.rows(), kMaxStates);
  EXPECT_NEAR(std::sqrt(P(kDVE, kDVE)), 0.3, 1e-15);
  EXPECT_NEAR(std::sqrt(P(kPhiN, kPhiN)), 0.2 * units::kDegToRad, 1e-15);
  EXPECT_NEAR(std::sqrt(P(kPhiU, kPhiU)), 1.0 * units::kDegToRad, 1e-15);
  EXPECT_NEAR(std::sqrt(P(kDriftZ, kDriftZ)), 10.0 * units::kDegPerHourToRadPerSec, 1e-18);
  EXPECT_NEAR(std::sqrt(P(kAccelBiasY, kAccelBiasY)), 0.02, 1e-15);
  EXPECT_EQ((P - ErrMat(P.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
}

TEST(KalmanOptions, UnknownKeysAndBadValuesAreReportedTogether) {
  const std::string err = ErrorOf("mode: closedloop\ndrift_sigma: 1.0\ngate_chi2: fast\n");
  EXPECT_NE(err.find("kalman.mode"), std::string::npos) << err;
  EXPECT_NE(err.find("open_loop|closed_loop"), std::string::npos) << err;
  EXPECT_NE(err.find("drift_sigma"), std::string::npos) << err;
  EXPECT_NE(err.find("gate_chi2"), std::string::npos) << err;
  EXPECT_NE(ErrorOf("projection: heading").find("full|heading_only"), std::string::npos);
  EXPECT_NE(ErrorOf("feedback: some").find("auto|all|determined"), std::string::npos);
}

TEST(KalmanOptions, ValidateRejectsNonsense) {
  std::string why;
  KalmanOptions o;
  o.drift_sigma_deg_per_h = 0.0;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("drift_sigma_deg_per_h"), std::string::npos);
  o = KalmanOptions{};
  o.propagation_interval_s = -1.0;
  EXPECT_FALSE(o.Validate(&why));
  o = KalmanOptions{};
  o.arw_deg_per_sqrt_h = -0.1;
  EXPECT_FALSE(o.Validate(&why));
  o = KalmanOptions{};
  o.gate_chi2 = std::nan("");
  EXPECT_FALSE(o.Validate(&why));
  o = KalmanOptions{};
  o.feedback_heading_sigma_deg = 0.0;
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("feedback_heading_sigma_deg"), std::string::npos);
  o = KalmanOptions{};
  o.feedback_drift_sigma_deg_per_h = std::nan("");
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("feedback_drift_sigma_deg_per_h"), std::string::npos);
  EXPECT_NE(ErrorOf("feedback_drift_sigma_deg_per_h: -1").find("feedback_drift_sigma_deg_per_h"),
            std::string::npos);
}

}  // namespace
}  // namespace driftlab
