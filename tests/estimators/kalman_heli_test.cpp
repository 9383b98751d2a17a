// The Kalman drift estimator on the paper's 60-minute helicopter scenario (drift [2, -1.5, 1]
// deg/h, ARW 0.005 deg/sqrt(h), VRW 0.01 m/s/sqrt(h), GNSS 0.05 m/s at 10 Hz): the default mode's
// bounds, the RTS pass, the transient, a 5-minute outage and a 0.7 s GNSS latency.
#include <gtest/gtest.h>

#include <cmath>

#include "driftlab/core/units.h"
#include "driftlab/estimators/kalman_estimator.h"
#include "driftlab/estimators/kalman_track.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kToDegH = units::kRadPerSecToDegPerHour;

Vec3 ErrorDegH(const DriftEstimate& e, const Flight& f) {
  return (e.drift_b - *f.truth_drift_b) * kToDegH;
}

// The bounds: |error| < 0.1 deg/h on x and y, < 0.3 deg/h on z, each within 3 sigma.
void ExpectWithinBounds(const DriftEstimate& e, const Flight& f, const char* what) {
  const Vec3 err = ErrorDegH(e, f);
  const Vec3 sig = e.sigma_b * kToDegH;
  std::printf("%s: error [%.4f, %.4f, %.4f] deg/h, sigma [%.4f, %.4f, %.4f] deg/h\n", what, err.x(),
              err.y(), err.z(), sig.x(), sig.y(), sig.z());
  const Vec3 bound(0.1, 0.1, 0.3);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::abs(err(a)), bound(a)) << what << " axis " << a;
    EXPECT_LT(std::abs(err(a)), 3.0 * sig(a)) << what << " axis " << a;
    EXPECT_GT(sig(a), 0.0) << what << " axis " << a;
  }
}

double Figure(const DriftEstimate& e, const std::string& name) {
  for (const auto& [k, v] : e.diagnostics.figures)
    if (k == name) return v;
  ADD_FAILURE() << "no figure " << name;
  return kNaN;
}

class KalmanHeli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = new sim::SimOutput(sim::Simulate(test::HeliScenario(), {}));
    flight_ = new test::OptFlight(sim::ToFlight(*sim_));
  }
  static void TearDownTestSuite() {
    delete flight_;
    delete sim_;
  }
  static sim::SimOutput* sim_;
  static test::OptFlight* flight_;
};
sim::SimOutput* KalmanHeli::sim_ = nullptr;
test::OptFlight* KalmanHeli::flight_ = nullptr;

TEST_F(KalmanHeli, DefaultModeMeetsTheBoundsWithinThreeSigma) {
  ASSERT_GT(flight_->DurationS(), 3590.0);
  EXPECT_EQ(flight_->kalman.mode, KalmanMode::kClosedLoop);  // the default
  const DriftEstimate e = KalmanEstimator(flight_->kalman).Run(*flight_);
  EXPECT_EQ(e.method, "kalman");
  ExpectWithinBounds(e, *flight_, "kalman (closed loop)");
  // Consistent innovations: the mean NIS of a 2-dof measurement is 2.
  EXPECT_NEAR(Figure(e, "nis_mean"), 2.0, 0.1);
  EXPECT_EQ(e.diagnostics.gnss_epochs, static_cast<long>(flight_->gnss.size()));
  EXPECT_EQ(e.diagnostics.updates + e.diagnostics.rejected, e.diagnostics.gnss_epochs);
  // The 99.9 % gate rejects about 0.1 % of consistent epochs.
  EXPECT_LT(e.diagnostics.rejected, 0.003 * e.diagnostics.gnss_epochs);
  // History at 1 s with sigmas, ending at the final estimate.
  ASSERT_GT(e.history.size(), 3500u);
  EXPECT_EQ(e.history.back().drift_b, e.drift_b);
  EXPECT_LT((e.history.back().t_ns - flight_->imu.back().t_ns), SecondsToNs(0.2));
  std::printf("summary: %s\n", e.summary.c_str());
}

// The paper's open loop on the same flight: the free-inertial velocity error reaches tens of
// m/s and the linearisation is strained; the errors are small in deg/h but several sigma, which
// is why the closed loop is the default.
TEST_F(KalmanHeli, OpenLoopIsStrainedByTheHourLongFreeInertialRun) {
  test::OptFlight f = *flight_;
  f.kalman.mode = KalmanMode::kOpenLoop;
  const DriftEstimate e = KalmanEstimator(f.kalman).Run(f);
  const Vec3 err = ErrorDegH(e, f);
  const Vec3 z = (e.drift_b - *f.truth_drift_b).cwiseQuotient(e.sigma_b);
  std::printf("kalman (open loop): error [%.4f, %.4f, %.4f] deg/h = [%.1f, %.1f, %.1f] sigma\n",
              err.x(), err.y(), err.z(), z.x(), z.y(), z.z());
  EXPECT_GT(Figure(e, "max_abs_mismatch_mps"), 20.0);
  EXPECT_GT(z.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_FALSE(e.diagnostics.notes.empty());
}

// RTS: for constant drifts the smoothed history is the whole-flight estimate at every epoch,
// i.e. flat at the final filtered value with the final sigma.
TEST_F(KalmanHeli, RtsHistoryIsFlatAtTheFinalFilteredEstimate) {
  const DriftEstimate f = KalmanEstimator(flight_->kalman, false).Run(*flight_);
  KalmanEstimator rts(flight_->kalman, true);
  EXPECT_EQ(rts.name(), "kalman_rts");
  const DriftEstimate s = rts.Run(*flight_);
  EXPECT_EQ(s.method, "kalman_rts");
  ExpectWithinBounds(s, *flight_, "kalman_rts");
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.drift_b(a), f.drift_b(a), 1e-6 * f.sigma_b(a));
  double max_dev = 0.0, max_sig_dev = 0.0;
  for (const DriftHistorySample& h : s.history) {
    max_dev =
        std::max(max_dev, (h.drift_b - s.drift_b).cwiseQuotient(s.sigma_b).cwiseAbs().maxCoeff());
    max_sig_dev = std::max(max_sig_dev,
                           (h.sigma_b - s.sigma_b).cwiseQuotient(s.sigma_b).cwiseAbs().maxCoeff());
  }
  std::printf("RTS history: max deviation from the final value %.2e sigma, of sigma %.2e\n",
              max_dev, max_sig_dev);
  EXPECT_LT(max_dev, 1e-3);
  EXPECT_LT(max_sig_dev, 1e-3);
  // The filtered history is not flat (it converges).
  EXPECT_GT(std::abs(f.history.front().drift_b.x() - f.drift_b.x()) * kToDegH, 1.0);
}

// The transient. Two measures: (a) the issue's, the time after which the estimate stays within
// 2 final sigmas of its final value; with final sigmas of 0.005-0.009 deg/h the band is a few
// thousandths of a deg/h, so it measures when the ARW-limited wandering becomes that small
// (20-27 min on this flight). (b) Within the x/y accuracy bound of 0.1 deg/h: x and y (levelled
// directly by the velocity errors) settle in minutes, z (the heading drift, observable only
// through turns) after the second turn, in the paper's 10-20 min.
TEST_F(KalmanHeli, TransientIsReported) {
  const DriftEstimate e = KalmanEstimator(flight_->kalman).Run(*flight_);
  const Vec3 t_2sigma(Figure(e, "transient_x_s"), Figure(e, "transient_y_s"),
                      Figure(e, "transient_z_s"));
  const Vec3 t_01 = SettlingTimeS(e.history, e.drift_b, Vec3::Constant(0.1 / kToDegH));
  std::printf(
      "transient: within 2 final sigma [%.0f, %.0f, %.0f] s; within 0.1 deg/h "
      "[%.0f, %.0f, %.0f] s\n",
      t_2sigma.x(), t_2sigma.y(), t_2sigma.z(), t_01.x(), t_01.y(), t_01.z());
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(t_2sigma(a), 600.0) << a;
    EXPECT_LT(t_2sigma(a), 2400.0) << a;  // well before the end of the hour
  }
  EXPECT_LT(t_01.x(), 600.0);
  EXPECT_LT(t_01.y(), 600.0);
  EXPECT_GT(t_01.z(), 600.0);
  EXPECT_LT(t_01.z(), 1200.0);
}

// A 5-minute GNSS outage mid-flight: prediction-only epochs every second, the velocity and
// attitude sigmas grow, no update happens, the drift estimate and its sigma are held (constant
// drifts have no process noise), and the final error stays within the bounds.
TEST(KalmanOutage, SigmasGrowNoUpdatesAndTheBoundsHold) {
  sim::Scenario sc = test::HeliScenario();
  const double t0 = 1500.0, t1 = 1800.0;
  sc.gnss.outages = {{t0, t1 - t0}};
  const sim::SimOutput so = sim::Simulate(sc, {});
  const test::OptFlight f = sim::ToFlight(so);
  const DriftEstimate e = KalmanEstimator(f.kalman).Run(f);
  ExpectWithinBounds(e, f, "kalman with a 5-min outage");
  for (const InnovationSample& in : e.diagnostics.innovations) {
    const double t = NsToSeconds(in.t_ns);
    EXPECT_FALSE(t >= t0 && t < t1) << "update at " << t;
  }

  const KalmanTrack tr = RunKalmanClosedLoop(f, f.kalman, false);
  size_t first = 0, last = 0;
  long predictions = 0;
  for (size_t k = 0; k < tr.t_ns.size(); ++k) {
    const double t = NsToSeconds(tr.t_ns[k]);
    if (t < t0) first = k;
    if (t < t1) last = k;
    if (t >= t0 && t < t1) {
      EXPECT_FALSE(tr.has_measurement[k]);
      predictions += tr.has_measurement[k] ? 0 : 1;
      if (k > first + 1) {
        EXPECT_GE(tr.sigma_dv_mps[k].norm(), tr.sigma_dv_mps[k - 1].norm()) << t;
        EXPECT_GE(tr.sigma_phi_rad[k].head<2>().norm(), tr.sigma_phi_rad[k - 1].head<2>().norm())
            << t;
        EXPECT_EQ(tr.drift_b[k], tr.drift_b[k - 1]) << t;
        EXPECT_NEAR(tr.sigma_b[k].norm(), tr.sigma_b[k - 1].norm(), 1e-9 * tr.sigma_b[k].norm());
      }
    }
  }
  EXPECT_GE(predictions, 295);
  EXPECT_LE(predictions, 301);
  const double grow = tr.sigma_dv_mps[last].norm() / tr.sigma_dv_mps[first].norm();
  std::printf(
      "outage: %ld prediction epochs, sigma dV %.3f -> %.3f m/s (x%.0f), tilt sigma "
      "%.1f -> %.1f arcsec\n",
      predictions, tr.sigma_dv_mps[first].norm(), tr.sigma_dv_mps[last].norm(), grow,
      tr.sigma_phi_rad[first].head<2>().norm() / units::kArcsecToRad,
      tr.sigma_phi_rad[last].head<2>().norm() / units::kArcsecToRad);
  EXPECT_GT(grow, 10.0);
  // Updates resume when GNSS returns: the velocity sigma is back near its pre-outage level.
  EXPECT_LT(tr.sigma_dv_mps.back().norm(), 2.0 * tr.sigma_dv_mps[first].norm());
}

// GNSS latency 0.7 s in the data. With the latency applied (Flight.gnss[].t_ns = t_log - 0.7 s)
// the bounds hold; comparing at the logging time instead puts the turn accelerations (2.6 m/s^2
// x 0.7 s = 1.8 m/s) into the mismatch: the gate rejects the turns (long enough runs of them end
// in an ungated update after the lock-out limit), and what passes biases the heading drift;
// without the gate the estimate is ruined.
TEST(KalmanLatency, LatencyCorrectedMeetsTheBoundsUncorrectedIsWorse) {
  sim::Scenario sc = test::HeliScenario();
  sc.gnss.latency_s = 0.7;
  const sim::SimOutput so = sim::Simulate(sc, {});
  const test::OptFlight corrected = sim::ToFlight(so);
  ASSERT_DOUBLE_EQ(corrected.gnss_latency_s, 0.7);
  ASSERT_EQ(corrected.gnss[10].t_log_ns - corrected.gnss[10].t_ns, SecondsToNs(0.7));
  test::OptFlight uncorrected = corrected;
  uncorrected.gnss_latency_s = 0.0;
  for (GnssSample& g : uncorrected.gnss) g.t_ns = g.t_log_ns;

  const DriftEstimate ec = KalmanEstimator(corrected.kalman).Run(corrected);
  ExpectWithinBounds(ec, corrected, "latency 0.7 s corrected");
  const DriftEstimate eu = KalmanEstimator(uncorrected.kalman).Run(uncorrected);
  const Vec3 err_c = ErrorDegH(ec, corrected), err_u = ErrorDegH(eu, uncorrected);
  std::printf(
      "latency uncorrected: error [%.4f, %.4f, %.4f] deg/h, %ld of %ld epochs rejected "
      "(corrected: %ld)\n",
      err_u.x(), err_u.y(), err_u.z(), eu.diagnostics.rejected, eu.diagnostics.gnss_epochs,
      ec.diagnostics.rejected);
  EXPECT_GT(err_u.norm(), 2.0 * err_c.norm());
  EXPECT_GT(eu.diagnostics.rejected, 10 * ec.diagnostics.rejected);
  EXPECT_GT(Figure(eu, "gate_lockout_updates"), 0.0);
  EXPECT_EQ(Figure(ec, "gate_lockout_updates"), 0.0);
  EXPECT_GT(Figure(eu, "nis_mean"), Figure(ec, "nis_mean"));

  uncorrected.kalman.gate_chi2 = 0.0;  // no gate
  const DriftEstimate en = KalmanEstimator(uncorrected.kalman).Run(uncorrected);
  const Vec3 err_n = ErrorDegH(en, uncorrected);
  std::printf("latency uncorrected, no gate: error [%.4f, %.4f, %.4f] deg/h\n", err_n.x(),
              err_n.y(), err_n.z());
  EXPECT_GT(std::abs(err_n.z()), 0.3);
}

// Horizontal accelerometer biases (300 and -200 micro-g) in the data: without the extra states
// the drifts absorb them and are off by tens of their sigmas; with accel_bias_states the same
// model grows to 10 states, the bounds hold and the biases are recovered.
TEST(KalmanAccelBias, ExtraStatesAbsorbTheAccelerometerBias) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.accel_bias_mps2 = Vec3(0.003, -0.002, 0.0);
  const sim::SimOutput so = sim::Simulate(sc, {});
  test::OptFlight f = sim::ToFlight(so);
  f.kalman.accel_bias_states = false;  // the paper's 8 states (10 are the default)
  const DriftEstimate without = KalmanEstimator(f.kalman).Run(f);
  f.kalman.accel_bias_states = true;
  const DriftEstimate with = KalmanEstimator(f.kalman).Run(f);
  const Vec3 err0 = ErrorDegH(without, f);
  const Vec3 sig0 = without.sigma_b * units::kRadPerSecToDegPerHour;
  std::printf("accel bias, 8 states: error [%.4f, %.4f, %.4f] deg/h, sigma [%.4f, %.4f, %.4f]\n",
              err0.x(), err0.y(), err0.z(), sig0.x(), sig0.y(), sig0.z());
  EXPECT_GT(err0.cwiseQuotient(sig0).cwiseAbs().maxCoeff(), 10.0);
  EXPECT_GT(err0.cwiseAbs().maxCoeff(), 10.0 * ErrorDegH(with, f).cwiseAbs().maxCoeff());
  EXPECT_EQ(Figure(with, "states"), 10.0);
  ExpectWithinBounds(with, f, "accel bias, 10 states");
  const Eigen::Vector2d b(Figure(with, "accel_bias_x_mps2"), Figure(with, "accel_bias_y_mps2"));
  const Eigen::Vector2d sb(Figure(with, "accel_bias_sigma_x_mps2"),
                           Figure(with, "accel_bias_sigma_y_mps2"));
  std::printf("accel bias estimate [%.6f, %.6f] +/- [%.6f, %.6f] m/s^2 (truth [0.003, -0.002])\n",
              b.x(), b.y(), sb.x(), sb.y());
  EXPECT_NEAR(b.x(), 0.003, 3.0 * sb.x());
  EXPECT_NEAR(b.y(), -0.002, 3.0 * sb.y());
  EXPECT_LT(sb.maxCoeff(), 2e-4);
}

}  // namespace
}  // namespace driftlab
