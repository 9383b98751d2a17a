// The compensation loop (method 2) on noise-free straight flights: its closed-loop dynamics
// (damping 1/sqrt(2), envelope time constant 2/K1), the signs of its steady state (the
// conventions page), the known-drift answer at any heading, the heading-error coupling it
// cannot avoid, and the strict `compensation:` options.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <memory>

#include "driftlab/core/earth.h"
#include "driftlab/core/input_error.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/io/strict_yaml.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDegH = units::kDegPerHourToRadPerSec;
constexpr double kLatDeg = 55.75;

/// Straight and level at 50 m/s, perfect sensors and GNSS (10 Hz), 50 Hz IMU. The drift is
/// added to the gyro increments from t_on_s on (a step "switched on").
Flight StraightFlight(double duration_s, double heading_deg, const Vec3& drift_b, double t_on_s) {
  sim::Scenario sc;
  sc.profile = test::StraightProfile(duration_s, 50.0, kLatDeg);
  sc.profile.heading_deg = heading_deg;
  sc.imu.rate_hz = 50.0;
  sc.gnss.rate_hz = 10.0;
  sc.gnss.sigma_v_mps = 0.0;
  sc.gnss.sigma_pos_m = 0.0;
  sim::SimulateOptions so;
  so.perfect_sensors = true;
  test::OptFlight f = sim::ToFlight(sim::Simulate(sc, so));
  TimeNs prev = f.initial.t_ns;
  for (ImuSample& s : f.imu) {
    if (NsToSeconds(s.t_ns) > t_on_s + 1e-9) s.dtheta_b += drift_b * DtSeconds(prev, s.t_ns);
    prev = s.t_ns;
  }
  f.truth_drift_b = drift_b;
  return f;
}

struct SecondOrderFit {
  double damping = 0.0;
  double time_constant_s = 0.0;  ///< 1 / (zeta w0): the envelope exp(-t / tau)
  double steady = 0.0;
};

/// Fit y_k = a1 y_{k-1} + a2 y_{k-2} + c to a noise-free sampled response (period T) and map the
/// discrete poles z = exp(s T) back to s = -sigma +- i w_d: zeta = sigma / |s|, tau = 1 / sigma.
SecondOrderFit FitSecondOrder(const std::vector<double>& y, double T) {
  const int n = static_cast<int>(y.size()) - 2;
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) {
    A(k, 0) = y[k + 1];
    A(k, 1) = y[k];
    A(k, 2) = 1.0;
    b(k) = y[k + 2];
  }
  const Eigen::Vector3d th = A.colPivHouseholderQr().solve(b);
  const double a1 = th(0), a2 = th(1);
  const std::complex<double> z = (a1 + std::sqrt(std::complex<double>(a1 * a1 + 4.0 * a2))) / 2.0;
  const std::complex<double> s = std::log(z) / T;
  SecondOrderFit f;
  f.damping = -s.real() / std::abs(s);
  f.time_constant_s = -1.0 / s.real();
  f.steady = th(2) / (1.0 - a1 - a2);
  return f;
}

/// dV_E or dV_N (INS - GNSS) at the GNSS epochs in (t0, t1].
std::vector<double> Mismatch(const DriftEstimate& e, int axis, double t0, double t1) {
  std::vector<double> y;
  for (const InnovationSample& s : e.diagnostics.innovations) {
    const double t = NsToSeconds(s.t_ns);
    if (t > t0 && t <= t1) y.push_back(axis == 0 ? s.innov_e_mps : s.innov_n_mps);
  }
  return y;
}

TEST(CompensationLoop, StepResponseHasDamping0707AndTimeConstant2OverK1) {
  const double t_step = 100.0;
  const Vec3 drift_b = Vec3(2.0, -1.5, 0.0) * kDegH;
  for (double k1 : {0.1, 0.2}) {
    test::OptFlight f = StraightFlight(400.0, 0.0, drift_b, t_step);
    f.compensation.k1_per_s = k1;
    const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
    // Before the step the loop rests at zero.
    for (double v : Mismatch(e, 0, 0.0, t_step)) ASSERT_LT(std::abs(v), 1e-5);
    for (int axis : {0, 1}) {
      const std::vector<double> y = Mismatch(e, axis, t_step, t_step + 15.0 / k1);
      const SecondOrderFit fit = FitSecondOrder(y, 0.1);
      // Overshoot of the step response, the classical cross-check: exp(-pi zeta/sqrt(1-zeta^2))
      // = exp(-pi) = 4.32 % at zeta = 1/sqrt(2).
      double peak = 0.0;
      for (double v : y) peak = std::abs(v) > std::abs(peak) ? v : peak;
      const double overshoot = peak / fit.steady - 1.0;
      std::printf(
          "K1 = %.2f, dV%c: damping %.4f, time constant %.3f s (2/K1 = %.1f s), overshoot "
          "%.2f %%, steady %.5f m/s\n",
          k1, axis == 0 ? 'E' : 'N', fit.damping, fit.time_constant_s, 2.0 / k1, 100.0 * overshoot,
          fit.steady);
      EXPECT_NEAR(fit.damping, 1.0 / std::sqrt(2.0), 0.03);
      EXPECT_NEAR(fit.time_constant_s, 2.0 / k1, 0.03 * 2.0 / k1);
      EXPECT_NEAR(overshoot, std::exp(-units::kPi), 0.005);
    }
  }
}

TEST(CompensationLoop, SteadyStateSignsAreTheConventions) {
  // docs/conventions.md: with Phi' = -C_n_b drift_b + w_c_n + ..., the loop settles at
  //   w_c_n = (C_n_b drift_b)_{E,N},  dV_E = (C d)_N / (K2 + 1/R),  dV_N = -(C d)_E / (K2 + 1/R),
  // and the estimate P^T w_c_n equals drift_b with the sign of the value subtracted from the
  // gyros (Strapdown::SetGyroDrift, Flight::truth_drift_b).
  const Vec3 drift_b = Vec3(2.0, -1.5, 0.0) * kDegH;
  for (double heading_deg : {0.0, 90.0, 225.0}) {
    test::OptFlight f = StraightFlight(600.0, heading_deg, drift_b, 0.0);
    f.compensation.history = CompensationHistory::kRaw;
    const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
    const double g = earth::NormalGravity(f.initial.lat_rad, f.initial.h_m);
    const double k2 = CompensationK2(f.compensation.k1_per_s, g);
    const earth::Radii R = earth::RadiiAt(f.initial.lat_rad);
    const Vec3 cd = f.initial.C_n_b() * drift_b;  // (C d) in E, N, U
    const double dve = cd.y() / (k2 + 1.0 / (R.R_N + f.initial.h_m));
    const double dvn = -cd.x() / (k2 + 1.0 / (R.R_M + f.initial.h_m));
    const InnovationSample& last = e.diagnostics.innovations.back();
    std::printf("heading %5.1f: dV_E %.5f (expect %.5f), dV_N %.5f (expect %.5f) m/s\n",
                heading_deg, last.innov_e_mps, dve, last.innov_n_mps, dvn);
    EXPECT_NEAR(last.innov_e_mps, dve, 0.01 * drift_b.norm() / k2);
    EXPECT_NEAR(last.innov_n_mps, dvn, 0.01 * drift_b.norm() / k2);
    // The loop's instantaneous estimate at the end (noise free): the drift itself.
    const DriftHistorySample& h = e.history.back();
    EXPECT_NEAR(h.drift_b.x(), drift_b.x(), 0.005 * kDegH);
    EXPECT_NEAR(h.drift_b.y(), drift_b.y(), 0.005 * kDegH);
    EXPECT_TRUE(std::isnan(h.drift_b.z()));
    // The settled mean: the same, z not estimated (NaN, never 0).
    EXPECT_NEAR(e.drift_b.x(), drift_b.x(), 0.01 * kDegH);
    EXPECT_NEAR(e.drift_b.y(), drift_b.y(), 0.01 * kDegH);
    EXPECT_TRUE(std::isnan(e.drift_b.z()));
    EXPECT_TRUE(std::isnan(e.sigma_b.z()));
  }
}

TEST(CompensationLoop, HeadingErrorBiasesTheRateFeedbackAsPredicted) {
  // A z drift turns the platform about Up: Phi_U(t) = -d_z t. The horizontal loop then holds
  // Phi_E,N steady only if w_c_n also cancels -w_in_n x Phi, i.e. it carries the extra rate
  // e_n = (w_in_n x Phi_U e_U)_{E,N} = Phi_U [w_N, -w_E]: a bias the loop cannot tell from drift.
  // Heading north at 50 m/s: w_N = Omega cos(lat), w_E = -V/R.
  const double dz = 5.0 * kDegH;
  const double duration_s = 1200.0;
  test::OptFlight f = StraightFlight(duration_s, 0.0, Vec3(0.0, 0.0, dz), 0.0);
  const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
  const earth::Radii R = earth::RadiiAt(f.initial.lat_rad);
  const double w_n = earth::kOmegaIe * std::cos(f.initial.lat_rad);
  const double w_e = -50.0 / (R.R_M + f.initial.h_m);
  // Mean of Phi_U over the usable epochs (settle_s .. end).
  const double phi_u_mean = -dz * 0.5 * (f.compensation.settle_s + duration_s);
  const double ex = phi_u_mean * w_n, ey = -phi_u_mean * w_e;  // heading north: x = E, y = N
  std::printf("heading-error coupling: x %.4f (predicted %.4f), y %.4f (predicted %.4f) deg/h\n",
              e.drift_b.x() / kDegH, ex / kDegH, e.drift_b.y() / kDegH, ey / kDegH);
  EXPECT_NEAR(e.drift_b.x(), ex, 0.1 * std::abs(ex));
  EXPECT_NEAR(e.drift_b.y(), ey, 0.2 * std::abs(ey));
}

TEST(CompensationLoop, K2IsDerivedForDamping0707) {
  EXPECT_NEAR(CompensationK2(0.1, 10.0), 0.0005, 1e-15);  // the paper's K2 for K1 = 0.1
  test::OptFlight f = StraightFlight(60.0, 0.0, Vec3::Zero(), 0.0);
  const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
  double damping = 0.0, tau = 0.0, k2 = 0.0;
  for (const auto& [k, v] : e.diagnostics.figures) {
    if (k == "damping") damping = v;
    if (k == "envelope_time_constant_s") tau = v;
    if (k == "k2_per_m") k2 = v;
  }
  EXPECT_NEAR(damping, 1.0 / std::sqrt(2.0), 1e-3);  // 1/R shifts it by 3e-4
  EXPECT_DOUBLE_EQ(tau, 20.0);
  EXPECT_NEAR(k2, 0.1 * 0.1 / (2.0 * earth::NormalGravity(f.initial.lat_rad, f.initial.h_m)),
              1e-15);
}

// --- options -------------------------------------------------------------------------------

CompensationOptions Load(const std::string& yaml) {
  return test::LoadOptionsSection(yaml, "compensation", &io::LoadCompensationOptions);
}

TEST(CompensationOptions, DefaultsAndStrictLoading) {
  const CompensationOptions d = Load("{}");
  EXPECT_DOUBLE_EQ(d.k1_per_s, 0.1);
  EXPECT_EQ(d.projection, DriftProjection::kFull);
  EXPECT_EQ(d.open_loop, OpenLoopFeedback::kHold);
  EXPECT_EQ(d.history, CompensationHistory::kRunningMean);
  std::string why;
  EXPECT_TRUE(d.Validate(&why)) << why;

  const CompensationOptions o = Load(
      "{k1_per_s: 0.2, projection: heading_only, settle_s: 30, gnss_gap_s: 2, open_loop: "
      "k1_zero, hold_tau_s: 10, batch_s: 50, history_rate_hz: 10, history: raw, manoeuvre: "
      "{enabled: false, turn_rate_on_deg_s: 3, turn_rate_off_deg_s: 2, horiz_accel_on_mps2: 1, "
      "horiz_accel_off_mps2: 0.5, filter_tau_s: 2}}");
  EXPECT_DOUBLE_EQ(o.k1_per_s, 0.2);
  EXPECT_EQ(o.projection, DriftProjection::kHeadingOnly);
  EXPECT_DOUBLE_EQ(o.settle_s, 30.0);
  EXPECT_DOUBLE_EQ(o.gnss_gap_s, 2.0);
  EXPECT_EQ(o.open_loop, OpenLoopFeedback::kK1Zero);
  EXPECT_DOUBLE_EQ(o.hold_tau_s, 10.0);
  EXPECT_DOUBLE_EQ(o.batch_s, 50.0);
  EXPECT_DOUBLE_EQ(o.history_rate_hz, 10.0);
  EXPECT_EQ(o.history, CompensationHistory::kRaw);
  EXPECT_FALSE(o.manoeuvre.enabled);
  EXPECT_DOUBLE_EQ(o.manoeuvre.turn_rate_on_deg_s, 3.0);
  EXPECT_DOUBLE_EQ(o.manoeuvre.turn_rate_off_deg_s, 2.0);
  EXPECT_DOUBLE_EQ(o.manoeuvre.horiz_accel_on_mps2, 1.0);
  EXPECT_DOUBLE_EQ(o.manoeuvre.horiz_accel_off_mps2, 0.5);
  EXPECT_DOUBLE_EQ(o.manoeuvre.filter_tau_s, 2.0);
  EXPECT_TRUE(o.Validate(&why)) << why;
}

TEST(CompensationOptions, RejectsUnknownDerivedAndBadKeysAllAtOnce) {
  try {
    Load("{k1_per_s: fast, k2_per_m: 0.001, projection: sideways, typo: 1, manoeuvre: {x: 1}}");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("compensation.k1_per_s"), std::string::npos) << m;
    EXPECT_NE(m.find("compensation.k2_per_m: K2 = K1^2 / (2 g)"), std::string::npos) << m;
    EXPECT_NE(m.find("compensation.projection"), std::string::npos) << m;
    EXPECT_NE(m.find("compensation.typo"), std::string::npos) << m;
    EXPECT_NE(m.find("compensation.manoeuvre.x"), std::string::npos) << m;
  }
}

TEST(CompensationOptions, ValidateRangesAndTheEstimatorRefusesBadOptions) {
  std::string why;
  CompensationOptions o;
  o.k1_per_s = 0.0;
  EXPECT_FALSE(o.Validate(&why));
  o = CompensationOptions{};
  o.manoeuvre.turn_rate_off_deg_s = 2.0;  // above turn_rate_on_deg_s = 1
  EXPECT_FALSE(o.Validate(&why));
  EXPECT_NE(why.find("turn_rate_off_deg_s"), std::string::npos);
  o = CompensationOptions{};
  o.manoeuvre.horiz_accel_off_mps2 = 1.0;
  EXPECT_FALSE(o.Validate(&why));
  o = CompensationOptions{};
  o.history_rate_hz = 0.0;
  EXPECT_FALSE(o.Validate(&why));

  test::OptFlight f = StraightFlight(10.0, 0.0, Vec3::Zero(), 0.0);
  f.compensation.batch_s = -1.0;
  EXPECT_THROW(CompensationEstimator(f.compensation).Run(f), InputError);
}

}  // namespace
}  // namespace driftlab
