// The compensation estimator on the paper's setting: the 60-minute helicopter cruise near Moscow
// (drift [2, -1.5, 1] deg/h, ARW 0.005 deg/sqrt(h), GNSS 0.05 m/s at 10 Hz). Accuracy, the
// short transient, the gaps in manoeuvres and outages, latency at the time of validity, and the
// heading-only projection against the full one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/estimators/compensation_estimator.h"
#include "driftlab/ins/free_inertial.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr double kDegH = units::kDegPerHourToRadPerSec;

/// The scenario as configured (100 Hz IMU), simulated once for this file.
const sim::Scenario& HeliScenarioOnce() {
  static const sim::Scenario sc = test::HeliScenario();
  return sc;
}
const Flight& HeliFlight() {
  static const test::OptFlight f = sim::ToFlight(sim::Simulate(HeliScenarioOnce(), {1}));
  return f;
}
const DriftEstimate& HeliEstimate() {
  static const DriftEstimate e = CompensationEstimator(CompensationOptions{}).Run(HeliFlight());
  return e;
}

struct Window {
  double t0, t1;
  bool turn;
};

/// The non-straight segments of a profile, [t0, t1) in s.
std::vector<Window> Manoeuvres(const sim::MotionProfile& p) {
  std::vector<Window> w;
  const std::vector<sim::SegmentSpan> spans = sim::SegmentSpans(p);
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const sim::Segment::Type type = p.segments[i].type;
    if (type != sim::Segment::Type::kStraight)
      w.push_back({spans[i].t0_s, spans[i].t1_s, type == sim::Segment::Type::kTurn});
  }
  return w;
}

bool InTurnCore(const std::vector<Window>& w, double t, double margin_s) {
  for (const Window& m : w)
    if (m.turn && t > m.t0 + margin_s && t < m.t1 - margin_s) return true;
  return false;
}
/// Farther than margin_s from every manoeuvre (turns and climb).
bool FarFromManoeuvres(const std::vector<Window>& w, double t, double margin_s) {
  for (const Window& m : w)
    if (t > m.t0 - margin_s && t < m.t1 + margin_s) return false;
  return true;
}

TEST(CompensationHeli, XAndYWithinTheBoundsAndNoLongTransient) {
  const Flight& f = HeliFlight();
  const DriftEstimate& e = HeliEstimate();
  const Vec3 truth = *f.truth_drift_b;
  const Vec3 err = (e.drift_b - truth) / kDegH;
  std::printf("heli 60 min: drift x %.4f +/- %.4f, y %.4f +/- %.4f deg/h; error x %.4f, y %.4f\n",
              e.drift_b.x() / kDegH, e.sigma_b.x() / kDegH, e.drift_b.y() / kDegH,
              e.sigma_b.y() / kDegH, err.x(), err.y());
  EXPECT_LT(std::abs(err.x()), 0.2);
  EXPECT_LT(std::abs(err.y()), 0.2);
  EXPECT_TRUE(std::isnan(e.drift_b.z()));
  EXPECT_TRUE(std::isnan(e.sigma_b.z()));
  EXPECT_GT(e.sigma_b.x(), 0.0);
  EXPECT_GT(e.sigma_b.y(), 0.0);

  // From 3 minutes on, every estimate in the history is within 0.5 deg/h of the truth.
  double at_3min_x = kNaN, at_3min_y = kNaN, worst = 0.0;
  int finite_after = 0;
  for (const DriftHistorySample& h : e.history) {
    const double t = NsToSeconds(h.t_ns);
    EXPECT_TRUE(std::isnan(h.drift_b.z()));
    if (t < 180.0 || !std::isfinite(h.drift_b.x())) continue;
    if (std::isnan(at_3min_x)) {
      at_3min_x = h.drift_b.x();
      at_3min_y = h.drift_b.y();
    }
    ++finite_after;
    worst = std::max(worst, (h.drift_b - truth).head<2>().cwiseAbs().maxCoeff() / kDegH);
  }
  ASSERT_TRUE(std::isfinite(at_3min_x));
  std::printf("at 3 min: x %.4f, y %.4f deg/h; worst |error| after 3 min %.4f deg/h\n",
              at_3min_x / kDegH, at_3min_y / kDegH, worst);
  EXPECT_NEAR(at_3min_x, truth.x(), 0.5 * kDegH);
  EXPECT_NEAR(at_3min_y, truth.y(), 0.5 * kDegH);
  EXPECT_LT(worst, 0.5);
  EXPECT_GT(finite_after, 3000);
}

TEST(CompensationHeli, TheCorrectionRemovesTheHorizontalDriftsVelocityError) {
  // The estimate is the value to subtract from the gyros: the free-inertial run corrected with
  // it (z left uncorrected: the loop does not see it) against the raw run and the run corrected
  // with the true x, y drift.
  const Flight& f = HeliFlight();
  const DriftEstimate& e = HeliEstimate();
  const Vec3 truth = *f.truth_drift_b;
  const auto before = RunFreeInertial(f, Vec3::Zero(), false);
  const auto after = RunFreeInertial(f, Vec3(e.drift_b.x(), e.drift_b.y(), 0.0), false);
  const auto ideal = RunFreeInertial(f, Vec3(truth.x(), truth.y(), 0.0), false);
  const auto rms = [](const VelocityErrorStats& s) { return std::hypot(s.rms_e_mps, s.rms_n_mps); };
  std::printf("free-inertial |dV| RMS: raw %.3f, corrected %.3f, true x/y %.3f m/s\n",
              rms(before.stats), rms(after.stats), rms(ideal.stats));
  EXPECT_LT(rms(after.stats), 0.25 * rms(before.stats));
  EXPECT_LT(rms(after.stats), rms(ideal.stats) + 0.1 * rms(before.stats));
  // The wrong sign makes it worse than doing nothing.
  const auto wrong = RunFreeInertial(f, Vec3(-e.drift_b.x(), -e.drift_b.y(), 0.0), false);
  EXPECT_GT(rms(wrong.stats), rms(before.stats));
}

TEST(CompensationHeli, GapsInManoeuvresAndTheMeanIgnoresThem) {
  const Flight& f = HeliFlight();
  const DriftEstimate& e = HeliEstimate();
  const std::vector<Window> w = Manoeuvres(HeliScenarioOnce().profile);
  int turn_rows = 0, straight_rows = 0;
  for (const DriftHistorySample& h : e.history) {
    const double t = NsToSeconds(h.t_ns);
    if (InTurnCore(w, t, 3.0)) {
      ++turn_rows;
      EXPECT_TRUE(std::isnan(h.drift_b.x()) && std::isnan(h.drift_b.y())) << "t = " << t;
      EXPECT_TRUE(std::isnan(h.sigma_b.x())) << "t = " << t;
    } else if (t > 120.0 && FarFromManoeuvres(w, t, 8.0)) {
      ++straight_rows;
      EXPECT_TRUE(std::isfinite(h.drift_b.x()) && std::isfinite(h.drift_b.y())) << "t = " << t;
    }
  }
  EXPECT_GT(turn_rows, 250);  // 6 turns, 300 s
  EXPECT_GT(straight_rows, 2800);
  // Epochs inside the turns are not fed back.
  long unused_in_turns = 0, used_far = 0, n_turn = 0, n_far = 0;
  for (const InnovationSample& s : e.diagnostics.innovations) {
    const double t = NsToSeconds(s.t_ns);
    if (InTurnCore(w, t, 3.0)) {
      ++n_turn;
      unused_in_turns += !s.used;
    } else if (FarFromManoeuvres(w, t, 8.0)) {
      ++n_far;
      used_far += s.used;
    }
  }
  EXPECT_EQ(unused_in_turns, n_turn);
  EXPECT_EQ(used_far, n_far);
  EXPECT_EQ(e.diagnostics.rejected + e.diagnostics.updates, e.diagnostics.gnss_epochs);

  // The mean ignores them: spoil every GNSS velocity the loop did not use by 3 m/s east; the
  // estimate and its history do not change by a bit.
  test::OptFlight spoiled = f;
  int n_spoiled = 0;
  for (size_t i = 0; i < e.diagnostics.innovations.size(); ++i) {
    if (e.diagnostics.innovations[i].used) continue;
    ASSERT_EQ(spoiled.gnss[i].t_ns, e.diagnostics.innovations[i].t_ns);
    spoiled.gnss[i].v_n.x() += 3.0;
    ++n_spoiled;
  }
  EXPECT_GT(n_spoiled, 2500);
  const DriftEstimate s = CompensationEstimator(spoiled.compensation).Run(spoiled);
  EXPECT_EQ(s.drift_b.x(), e.drift_b.x());
  EXPECT_EQ(s.drift_b.y(), e.drift_b.y());
  EXPECT_EQ(s.sigma_b.x(), e.sigma_b.x());
  ASSERT_EQ(s.history.size(), e.history.size());
  for (size_t i = 0; i < s.history.size(); i += 97)
    EXPECT_TRUE(s.history[i].drift_b.x() == e.history[i].drift_b.x() ||
                (std::isnan(s.history[i].drift_b.x()) && std::isnan(e.history[i].drift_b.x())));
}

TEST(CompensationHeli, LatencyIsHandledAtTheTimeOfValidity) {
  const Flight& f = HeliFlight();
  const DriftEstimate& e = HeliEstimate();
  // The same epochs logged 0.7 s late (the paper's latency): the flight carries the time of
  // validity, the loop compares there, nothing changes.
  test::OptFlight late = f;
  late.gnss_latency_s = 0.7;
  for (GnssSample& g : late.gnss) g.t_log_ns = g.t_ns + SecondsToNs(0.7);
  const DriftEstimate el = CompensationEstimator(late.compensation).Run(late);
  EXPECT_EQ(el.drift_b.x(), e.drift_b.x());
  EXPECT_EQ(el.drift_b.y(), e.drift_b.y());
  // Comparing at the logging time instead would see the turn's acceleration times the latency
  // (2.6 m/s^2 x 0.7 s) in the mismatch: the turns' innovations show it.
  test::OptFlight naive = late;
  naive.gnss.clear();
  for (GnssSample g : late.gnss) {
    g.t_ns = g.t_log_ns;
    if (g.t_ns <= naive.imu.back().t_ns) naive.gnss.push_back(g);
  }
  naive.compensation.manoeuvre.enabled = false;
  test::OptFlight right = f;
  right.compensation.manoeuvre.enabled = false;
  const std::vector<Window> w = Manoeuvres(HeliScenarioOnce().profile);
  const auto turn_rms = [&](const DriftEstimate& d) {
    double s = 0.0;
    int n = 0;
    for (const InnovationSample& i : d.diagnostics.innovations)
      if (InTurnCore(w, NsToSeconds(i.t_ns), 3.0)) {
        s += i.innov_e_mps * i.innov_e_mps + i.innov_n_mps * i.innov_n_mps;
        ++n;
      }
    return std::sqrt(s / n);
  };
  const double rms_right = turn_rms(CompensationEstimator(right.compensation).Run(right));
  const double rms_naive = turn_rms(CompensationEstimator(naive.compensation).Run(naive));
  std::printf("closed loop through the turns: |dV| RMS %.3f m/s at validity, %.3f at log time\n",
              rms_right, rms_naive);
  EXPECT_LT(rms_right, 0.3);
  EXPECT_GT(rms_naive, 0.5);
  EXPECT_GT(rms_naive, 4.0 * rms_right);
}

TEST(CompensationHeli, HeadingOnlyAgreesInLevelFlight) {
  test::OptFlight f = HeliFlight();
  f.compensation.projection = DriftProjection::kHeadingOnly;
  const DriftEstimate h = CompensationEstimator(f.compensation).Run(f);
  const DriftEstimate& e = HeliEstimate();
  // The usable epochs are level except the steady climb (pitch 5.7 deg for 60 s): 1e-4 relative.
  std::printf("heading_only vs full: x %.5f vs %.5f, y %.5f vs %.5f deg/h\n", h.drift_b.x() / kDegH,
              e.drift_b.x() / kDegH, h.drift_b.y() / kDegH, e.drift_b.y() / kDegH);
  EXPECT_NEAR(h.drift_b.x(), e.drift_b.x(), 0.002 * kDegH);
  EXPECT_NEAR(h.drift_b.y(), e.drift_b.y(), 0.002 * kDegH);
}

TEST(CompensationHeli, HeadingOnlyDiffersInBankedTurns) {
  // With the manoeuvre detection off the loop stays closed through the turns, and the two
  // projections see the same w_c_n (the projection only maps it to the body). In a coordinated
  // turn (pitch 0, roll r = atan(V psi' / g) = 15 deg) C_n_b^T = Ry(r)^T Rz(H): the full x is
  // cos(r) times the heading-only x, y is the same; in level flight they agree.
  test::OptFlight f = HeliFlight();
  f.compensation.manoeuvre.enabled = false;
  f.compensation.history = CompensationHistory::kRaw;
  f.compensation.history_rate_hz = 10.0;
  const DriftEstimate full = CompensationEstimator(f.compensation).Run(f);
  f.compensation.projection = DriftProjection::kHeadingOnly;
  const DriftEstimate head = CompensationEstimator(f.compensation).Run(f);
  ASSERT_EQ(full.history.size(), head.history.size());

  const std::vector<Window> w = Manoeuvres(HeliScenarioOnce().profile);
  size_t j = 0;
  double level_diff = 0.0, level_ref = 0.0, turn_diff = 0.0, turn_ref = 0.0, worst_ratio = 0.0;
  int n_level = 0, n_turn = 0;
  for (size_t i = 0; i < full.history.size(); ++i) {
    const double t = NsToSeconds(full.history[i].t_ns);
    const Vec3 a = full.history[i].drift_b, b = head.history[i].drift_b;
    if (!std::isfinite(a.x()) || t < 60.0) continue;
    while (j + 1 < f.truth.size() && f.truth[j].t_ns < full.history[i].t_ns) ++j;
    if (InTurnCore(w, t, 6.0)) {
      const double c = std::cos(f.truth[j].euler().roll_rad);
      turn_diff += (a - b).head<2>().squaredNorm();
      turn_ref += b.head<2>().squaredNorm();
      // Up to the computed tilt (the loop holds Phi_E,N ~ 2e-4 rad): 1e-3 of the norm.
      const double tol = 1e-3 * b.head<2>().norm() + 1e-6 * kDegH;
      EXPECT_NEAR(a.y(), b.y(), tol) << "t = " << t;
      EXPECT_NEAR(a.x(), c * b.x(), tol) << "t = " << t;
      worst_ratio = std::max(worst_ratio, 1.0 - c);
      ++n_turn;
    } else if (FarFromManoeuvres(w, t, 10.0)) {
      level_diff += (a - b).head<2>().squaredNorm();
      level_ref += b.head<2>().squaredNorm();
      ++n_level;
    }
  }
  const double level_rel = std::sqrt(level_diff / level_ref);
  const double turn_rel = std::sqrt(turn_diff / turn_ref);
  std::printf(
      "full vs heading-only raw output: relative RMS difference %.2e level, %.2e in turns "
      "(1 - cos(roll) = %.3f)\n",
      level_rel, turn_rel, worst_ratio);
  EXPECT_GT(n_turn, 2000);
  EXPECT_GT(n_level, 25000);
  EXPECT_LT(level_rel, 1e-4);
  EXPECT_GT(turn_rel, 0.01);
}

TEST(CompensationHeli, WithoutTheGapsTheTurnsWouldBiasTheMean) {
  // In a turn the heading error Phi_U (1 deg/h of z drift: up to 1 deg) meets the centripetal
  // acceleration (2.6 m/s^2) in dV' = f_n x Phi, the projection C_n_b drift_b turns faster than
  // the loop follows, and the loop reads both as tilt. Kept in the mean they cost tenths of a
  // deg/h; that is what the gaps are for.
  test::OptFlight f = HeliFlight();
  f.compensation.manoeuvre.enabled = false;
  const DriftEstimate all = CompensationEstimator(f.compensation).Run(f);
  const Vec3 err_all = (all.drift_b - *f.truth_drift_b) / kDegH;
  const Vec3 err = (HeliEstimate().drift_b - *f.truth_drift_b) / kDegH;
  std::printf("error with the turns in the mean: x %.4f, y %.4f deg/h (gaps: %.4f, %.4f)\n",
              err_all.x(), err_all.y(), err.x(), err.y());
  EXPECT_GT(err_all.head<2>().cwiseAbs().maxCoeff(), 0.3);
  EXPECT_LT(err.head<2>().cwiseAbs().maxCoeff(), 0.05);
}

/// |dV| at the first fed-back epoch after each open stretch (what the loop re-closes on).
std::vector<std::pair<double, double>> Reentries(const DriftEstimate& d, TimeNs gap_ns) {
  std::vector<std::pair<double, double>> r;  // (time, |dV|)
  bool was_used = true;
  TimeNs t_prev = 0;
  for (const InnovationSample& s : d.diagnostics.innovations) {
    const bool reentry = s.used && (!was_used || (t_prev > 0 && s.t_ns - t_prev > gap_ns));
    if (reentry) r.push_back({NsToSeconds(s.t_ns), std::hypot(s.innov_e_mps, s.innov_n_mps)});
    was_used = s.used;
    t_prev = s.t_ns;
  }
  return r;
}

TEST(CompensationHeli, OutagesOpenTheLoopAndHoldingTheFeedbackKeepsTheInsClose) {
  // 20 minutes at 50 Hz: straight, 90-deg turn, straight, 180-deg turn, straight; GNSS lost for
  // 150 s in the first leg. No z drift here, so that the turns show the open-loop policies and
  // not the heading error (see WithoutTheGapsTheTurnsWouldBiasTheMean).
  sim::Scenario sc = HeliScenarioOnce();
  sc.imu.rate_hz = 50.0;
  sc.imu.gyro_drift_deg_per_h.z() = 0.0;
  sc.profile.segments.resize(5);
  sc.profile.segments[0].duration_s = 600.0;
  sc.profile.segments[2].duration_s = 300.0;
  sc.profile.segments[4].duration_s = 200.0;
  sc.gnss.outages = {{300.0, 150.0}};
  const test::OptFlight f = sim::ToFlight(sim::Simulate(sc, {3}));
  const DriftEstimate e = CompensationEstimator(f.compensation).Run(f);
  const Vec3 truth = *f.truth_drift_b;
  double outages = 0.0, outage_s = 0.0;
  for (const auto& [k, v] : e.diagnostics.figures) {
    if (k == "outages") outages = v;
    if (k == "outage_s") outage_s = v;
  }
  EXPECT_EQ(outages, 1.0);
  EXPECT_NEAR(outage_s, 150.0, 0.2);
  int in_gap = 0;
  for (const DriftHistorySample& h : e.history) {
    const double t = NsToSeconds(h.t_ns);
    if (t > 301.0 && t < 450.0) {
      ++in_gap;
      EXPECT_TRUE(std::isnan(h.drift_b.x())) << "t = " << t;
    }
    if (t > 452.0 && t < 600.0) {
      EXPECT_TRUE(std::isfinite(h.drift_b.x())) << "t = " << t;
    }
  }
  EXPECT_GE(in_gap, 148);
  const Vec3 err = (e.drift_b - truth) / kDegH;
  std::printf("20 min with a 150-s outage: error x %.4f, y %.4f deg/h (sigma %.4f, %.4f)\n",
              err.x(), err.y(), e.sigma_b.x() / kDegH, e.sigma_b.y() / kDegH);
  EXPECT_LT(std::abs(err.x()), 0.2);
  EXPECT_LT(std::abs(err.y()), 0.2);

  // What the open loop does decides how far the INS wanders before the loop closes again. The
  // closed loop keeps a standing tilt Phi = 2 (C d) / K1 (20 s of drift, 2.4e-4 rad) balanced by
  // f_c; drop f_c and it accelerates the INS at g Phi (0.35 m/s over 150 s); drop w_c too and
  // the platform also drifts at the full 2.5 deg/h (1.8e-3 rad, ~1.3 m/s).
  test::OptFlight z = f, k1z = f;
  z.compensation.open_loop = OpenLoopFeedback::kZero;
  k1z.compensation.open_loop = OpenLoopFeedback::kK1Zero;
  const TimeNs gap = SecondsToNs(1.0);
  const auto r_hold = Reentries(e, gap);
  const auto r_zero = Reentries(CompensationEstimator(z.compensation).Run(z), gap);
  const auto r_k1z = Reentries(CompensationEstimator(k1z.compensation).Run(k1z), gap);
  ASSERT_EQ(r_hold.size(), 3u);  // after the outage and the two turns
  ASSERT_EQ(r_zero.size(), 3u);
  ASSERT_EQ(r_k1z.size(), 3u);
  for (int i = 0; i < 3; ++i)
    std::printf("re-entry at %6.1f s: |dV| %.3f hold, %.3f zero, %.3f k1_zero m/s\n",
                r_hold[i].first, r_hold[i].second, r_zero[i].second, r_k1z[i].second);
  EXPECT_NEAR(r_hold[0].first, 450.0, 0.2);
  EXPECT_LT(r_hold[0].second, 0.15);
  EXPECT_GT(r_zero[0].second, 0.6);
  EXPECT_GT(r_k1z[0].second, 0.2);
  // Through the turns hold is no worse than the literal K1 = 0 and better than zero.
  for (int i = 1; i < 3; ++i) {
    EXPECT_LT(r_hold[i].second, r_zero[i].second);
    EXPECT_LT(r_hold[i].second, 0.3);
  }
}

}  // namespace
}  // namespace driftlab
