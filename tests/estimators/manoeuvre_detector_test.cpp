// The manoeuvre detector: hysteresis, either-signal start and both-signal end, the low-pass, and
// the helicopter hour's turns and climb found where the motion profile put them.
#include "driftlab/estimators/manoeuvre_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

constexpr TimeNs kStepNs = 10'000'000;  // 100 Hz
constexpr double kStepS = 0.01;

ManoeuvreSignals Rate(double deg_s) {
  ManoeuvreSignals s;
  s.w_nb_b = Vec3(0.0, 0.0, units::DegToRad(deg_s));
  return s;
}

ManoeuvreOptions Unfiltered() {
  ManoeuvreOptions o;
  o.filter_tau_s = 0.0;
  return o;
}

TEST(ManoeuvreDetector, TurnRateHysteresis) {
  ManoeuvreDetector d(Unfiltered());  // on 1.0 deg/s, off 0.5 deg/s
  // A triangle 0 -> 2 -> 0 deg/s over 4 s: on above 1.0 (rising), off at or below 0.5 (falling).
  TimeNs t_on = -1, t_off = -1;
  for (int k = 1; k <= 400; ++k) {
    const double t = k * kStepS;
    const double r = t < 2.0 ? t : 4.0 - t;
    const bool was = d.in_manoeuvre();
    const bool now = d.Update(k * kStepNs, kStepS, Rate(r));
    if (now && !was) t_on = k * kStepNs;
    if (!now && was) t_off = k * kStepNs;
  }
  EXPECT_NEAR(NsToSeconds(t_on), 1.01, 1e-9);   // first sample above 1.0
  EXPECT_NEAR(NsToSeconds(t_off), 3.50, 1e-9);  // first sample at or below 0.5
  ASSERT_EQ(d.intervals().size(), 1u);
  EXPECT_NEAR(d.intervals()[0].DurationS(), 2.49, 1e-9);
  // Between the thresholds nothing changes state in either direction.
  ManoeuvreDetector q(Unfiltered());
  for (int k = 1; k <= 100; ++k) EXPECT_FALSE(q.Update(k * kStepNs, kStepS, Rate(0.9)));
}

TEST(ManoeuvreDetector, EitherSignalStartsBothMustEnd) {
  ManoeuvreDetector d(Unfiltered());  // accel on 0.5, off 0.25 m/s^2
  ManoeuvreSignals s;
  s.a_h_n = Eigen::Vector2d(0.3, 0.3);  // |a_h| = 0.42: between the thresholds
  EXPECT_FALSE(d.Update(1 * kStepNs, kStepS, s));
  s.a_h_n = Eigen::Vector2d(0.4, 0.4);  // 0.57 > 0.5
  EXPECT_TRUE(d.Update(2 * kStepNs, kStepS, s));
  // The acceleration drops below its off threshold but the rate is still high: stays on.
  s.a_h_n.setZero();
  s.w_nb_b = Vec3(units::DegToRad(0.8), 0.0, 0.0);
  EXPECT_TRUE(d.Update(3 * kStepNs, kStepS, s));
  s.w_nb_b.setZero();
  s.a_h_n = Eigen::Vector2d(0.3, 0.0);  // rate off, acceleration above 0.25: still on
  EXPECT_TRUE(d.Update(4 * kStepNs, kStepS, s));
  s.a_h_n = Eigen::Vector2d(0.2, 0.0);
  EXPECT_FALSE(d.Update(5 * kStepNs, kStepS, s));
  ASSERT_EQ(d.intervals().size(), 1u);
  EXPECT_EQ(d.intervals()[0].start_ns, 2 * kStepNs);
  EXPECT_EQ(d.intervals()[0].end_ns, 5 * kStepNs);
}

TEST(ManoeuvreDetector, LowPassIgnoresVibrationAndSpikes) {
  ManoeuvreOptions o;  // filter_tau_s = 1
  // +-5 deg/s at 20 Hz on roll (zero mean) and a single 0.01-s spike of 20 deg/s.
  ManoeuvreDetector filtered(o);
  ManoeuvreDetector raw(Unfiltered());
  bool any_filtered = false, any_raw = false;
  double max_filtered = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * kStepS;
    ManoeuvreSignals s;
    s.w_nb_b.x() = units::DegToRad(5.0) * std::sin(2.0 * units::kPi * 20.0 * t);
    if (k == 500) s.w_nb_b.z() = units::DegToRad(20.0);
    any_filtered |= filtered.Update(k * kStepNs, kStepS, s);
    any_raw |= raw.Update(k * kStepNs, kStepS, s);
    if (k > 10) max_filtered = std::max(max_filtered, filtered.turn_rate_radps());
  }
  EXPECT_FALSE(any_filtered);
  EXPECT_TRUE(any_raw);
  // First-order low-pass: the spike leaves 20 deg/s * 0.01 s / 1 s = 0.2 deg/s; the 20 Hz
  // vibration passes with gain 1/sqrt(1 + (2 pi 20)^2) ~ 0.008 -> 0.04 deg/s.
  EXPECT_LT(units::RadToDeg(max_filtered), 0.3);
  EXPECT_GT(units::RadToDeg(max_filtered), 0.15);
}

TEST(ManoeuvreDetector, DisabledNeverFires) {
  ManoeuvreOptions o;
  o.enabled = false;
  ManoeuvreDetector d(o);
  for (int k = 1; k <= 100; ++k) EXPECT_FALSE(d.Update(k * kStepNs, kStepS, Rate(90.0)));
  EXPECT_TRUE(d.intervals().empty());
}

TEST(ManoeuvreDetector, FinishClosesAnOpenManoeuvre) {
  ManoeuvreDetector d(Unfiltered());
  d.Update(kStepNs, kStepS, Rate(5.0));
  d.Finish(7 * kStepNs);
  ASSERT_EQ(d.intervals().size(), 1u);
  EXPECT_EQ(d.intervals()[0].end_ns, 7 * kStepNs);
}

struct Window {
  double t0, t1;
  bool climb;
};

/// The time windows [t0, t1) of the non-straight segments of a profile, s.
std::vector<Window> ManoeuvreWindows(const sim::MotionProfile& p) {
  std::vector<Window> w;
  const std::vector<sim::SegmentSpan> spans = sim::SegmentSpans(p);
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const sim::Segment::Type type = p.segments[i].type;
    if (type != sim::Segment::Type::kStraight)
      w.push_back({spans[i].t0_s, spans[i].t1_s, type == sim::Segment::Type::kClimb});
  }
  return w;
}

class Watch : public InsObserver {
 public:
  explicit Watch(const ManoeuvreOptions& o) : det(o) {}
  void OnImu(Strapdown& ins, const ImuSample& s) override {
    det.Update(s.t_ns, DtSeconds(ins.previous_state().t_ns, s.t_ns),
               SignalsFrom(ins, Vec3::Zero()));
  }
  ManoeuvreDetector det;
};

TEST(ManoeuvreDetector, FindsTheHelicopterTurnsAndClimb) {
  sim::Scenario sc = test::HeliScenario();
  sc.imu.rate_hz = 50;
  sim::SimulateOptions so;
  so.perfect_sensors = true;
  const Flight f = sim::ToFlight(sim::Simulate(sc, so));
  Strapdown ins(f.initial);
  Watch w{ManoeuvreOptions{}};
  RunInertial(f, ins, &w);
  w.det.Finish(f.imu.back().t_ns);

  const std::vector<Window> windows = ManoeuvreWindows(sc.profile);
  ASSERT_EQ(windows.size(), 7u);  // 6 turns and the climb
  // Each turn is one interval that starts inside its 5-s roll-in ramp and ends within a few
  // seconds of the roll-out. The climb shows its two pitch ramps (peak 1.8 deg/s) and nothing in
  // between: a steady climb is unaccelerated flight.
  const auto& iv = w.det.intervals();
  ASSERT_EQ(iv.size(), 8u);
  size_t j = 0;
  for (const Window& win : windows) {
    ASSERT_LT(j, iv.size());
    const double s0 = NsToSeconds(iv[j].start_ns), s1 = NsToSeconds(iv[j].end_ns);
    EXPECT_GT(s0, win.t0) << "window at " << win.t0 << " s";
    EXPECT_LT(s0, win.t0 + 5.0) << "window at " << win.t0 << " s";
    if (!win.climb) {
      EXPECT_GT(s1, win.t1 - 5.0) << "turn at " << win.t0 << " s";
      EXPECT_LT(s1, win.t1 + 5.0) << "turn at " << win.t0 << " s";
      ++j;
      continue;
    }
    EXPECT_LT(s1, win.t0 + 10.0);
    ++j;
    ASSERT_LT(j, iv.size());
    EXPECT_GT(NsToSeconds(iv[j].start_ns), win.t1 - 5.0);
    EXPECT_LT(NsToSeconds(iv[j].end_ns), win.t1 + 10.0);
    ++j;
  }
  EXPECT_EQ(j, iv.size());
  for (const ManoeuvreInterval& m : iv)
    std::printf("manoeuvre %7.2f .. %7.2f s\n", NsToSeconds(m.start_ns), NsToSeconds(m.end_ns));
}

}  // namespace
}  // namespace driftlab
