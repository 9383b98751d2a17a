#include "driftlab/sim/trajectory.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "driftlab/core/earth.h"
#include "driftlab/core/units.h"

namespace driftlab::sim {
namespace {

constexpr double kG0 = 9.80665;  // design gravity of the coordinated-turn roll

/// A rate switched on over ramp_s, held, and switched off over ramp_s: value and derivative.
struct Bump {
  double t0, duration, ramp, amplitude;
  void Eval(double t, double* v, double* dv) const {
    const double u = t - t0;
    *v = 0.0;
    *dv = 0.0;
    if (u < 0.0 || u > duration) return;
    const double w = units::kPi / ramp;
    if (u < ramp) {
      *v = amplitude * 0.5 * (1.0 - std::cos(w * u));
      *dv = amplitude * 0.5 * w * std::sin(w * u);
    } else if (u > duration - ramp) {
      const double r = duration - u;
      *v = amplitude * 0.5 * (1.0 - std::cos(w * r));
      *dv = -amplitude * 0.5 * w * std::sin(w * r);
    } else {
      *v = amplitude;
    }
  }
};

struct Profile {
  std::vector<Bump> turn, accel, climb;  // turn rate rad/s, accel m/s^2, vertical speed m/s
  static void Sum(const std::vector<Bump>& bumps, double t, double* v, double* dv) {
    *v = 0.0;
    *dv = 0.0;
    for (const Bump& b : bumps) {
      double bv, bdv;
      b.Eval(t, &bv, &bdv);
      *v += bv;
      *dv += bdv;
    }
  }
};

Profile Build(const MotionProfile& p) {
  Profile out;
  const std::vector<SegmentSpan> spans = SegmentSpans(p);
  double speed = p.speed_mps;
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const Segment& s = p.segments[i];
    const double t = spans[i].t0_s, duration = spans[i].t1_s - spans[i].t0_s;
    switch (s.type) {
      case Segment::Type::kStraight:
        break;
      case Segment::Type::kTurn: {
        const double rate = units::DegToRad(s.rate_deg_s) * (s.angle_deg < 0 ? -1.0 : 1.0);
        out.turn.push_back({t, duration, s.ramp_s, rate});
        break;
      }
      case Segment::Type::kClimb:
        out.climb.push_back({t, duration, s.ramp_s, s.height_m < 0 ? -s.rate_mps : s.rate_mps});
        break;
      case Segment::Type::kSpeed: {
        const double dv = s.to_mps - speed;
        out.accel.push_back({t, duration, s.ramp_s, dv < 0 ? -s.accel_mps2 : s.accel_mps2});
        speed = s.to_mps;
        break;
      }
    }
  }
  return out;
}

// ODE state: lat, lon, h, psi, V.
using State = Eigen::Matrix<double, 5, 1>;

State Derivative(const Profile& prof, double t, const State& y) {
  double r, dr, a, da, vu, dvu;
  Profile::Sum(prof.turn, t, &r, &dr);
  Profile::Sum(prof.accel, t, &a, &da);
  Profile::Sum(prof.climb, t, &vu, &dvu);
  const earth::Radii R = earth::RadiiAt(y(0));
  State d;
  d << y(4) * std::cos(y(3)) / (R.R_M + y(2)),
      y(4) * std::sin(y(3)) / ((R.R_N + y(2)) * std::cos(y(0))), vu, r, a;
  return d;
}

TruthPoint Evaluate(const Profile& prof, double t, const State& y) {
  double r, dr, a, da, vu, dvu;
  Profile::Sum(prof.turn, t, &r, &dr);
  Profile::Sum(prof.accel, t, &a, &da);
  Profile::Sum(prof.climb, t, &vu, &dvu);
  const double lat = y(0), h = y(2), psi = y(3), V = y(4);
  const double sp = std::sin(psi), cp = std::cos(psi);

  EulerAngles e;
  e.heading_rad = Wrap2Pi(psi);
  e.pitch_rad = std::atan2(vu, V);
  e.roll_rad = std::atan(V * r / kG0);
  const double dH = r;
  const double v2 = V * V + vu * vu;
  const double dpitch = v2 > 1e-12 ? (V * dvu - vu * a) / v2 : 0.0;
  const double droll = kG0 * (a * r + V * dr) / (kG0 * kG0 + V * V * r * r);

  TruthPoint tp;
  tp.nav.t_ns = SecondsToNs(t);
  tp.nav.lat_rad = lat;
  tp.nav.lon_rad = y(1);
  tp.nav.h_m = h;
  tp.nav.v_n = Vec3(V * sp, V * cp, vu);
  const Mat3 Rz = Eigen::AngleAxisd(-e.heading_rad, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 Rx = Eigen::AngleAxisd(e.pitch_rad, Vec3::UnitX()).toRotationMatrix();
  const Mat3 C_n_b = DcmFromEuler(e);
  tp.nav.q_n_b = Quat(C_n_b).normalized();

  const Vec3 w_nb_n =
      -dH * Vec3::UnitZ() + dpitch * (Rz * Vec3::UnitX()) + droll * (Rz * Rx * Vec3::UnitY());
  const Vec3 w_ie_n = earth::EarthRateN(lat);
  const Vec3 w_en_n = earth::TransportRateN(tp.nav.v_n, lat, h);
  const Vec3 a_n(a * sp + V * r * cp, a * cp - V * r * sp, dvu);
  const Vec3 g_n(0.0, 0.0, -earth::NormalGravity(lat, h));
  const Mat3 C_b_n = C_n_b.transpose();
  tp.w_ib_b = C_b_n * (w_nb_n + w_ie_n + w_en_n);
  tp.f_ib_b = C_b_n * (a_n - g_n + (2.0 * w_ie_n + w_en_n).cross(tp.nav.v_n));
  return tp;
}

}  // namespace

std::vector<SegmentSpan> SegmentSpans(const MotionProfile& p) {
  std::vector<SegmentSpan> spans;
  spans.reserve(p.segments.size());
  double t = 0.0;
  double speed = p.speed_mps;
  bool climbs = false;
  for (size_t i = 0; i < p.segments.size(); ++i) {
    const Segment& s = p.segments[i];
    const std::string at = "segments[" + std::to_string(i) + "]: ";
    if (s.ramp_s <= 0.0) throw std::invalid_argument(at + "segment ramp_s must be > 0");
    double duration = 0.0;
    switch (s.type) {
      case Segment::Type::kStraight:
        duration = s.duration_s;
        break;
      case Segment::Type::kTurn:
        if (s.rate_deg_s <= 0.0) throw std::invalid_argument(at + "turn rate_deg_s must be > 0");
        duration = std::abs(s.angle_deg) / s.rate_deg_s + s.ramp_s;
        break;
      case Segment::Type::kClimb:
        if (s.rate_mps <= 0.0) throw std::invalid_argument(at + "climb rate_mps must be > 0");
        duration = std::abs(s.height_m) / s.rate_mps + s.ramp_s;
        climbs = true;
        break;
      case Segment::Type::kSpeed:
        if (s.accel_mps2 <= 0.0) throw std::invalid_argument(at + "speed accel_mps2 must be > 0");
        duration = std::abs(s.to_mps - speed) / s.accel_mps2 + s.ramp_s;
        speed = s.to_mps;
        break;
    }
    if (!(duration > 0.0)) throw std::invalid_argument(at + "segment duration must be > 0");
    if (s.type != Segment::Type::kStraight && duration < 2.0 * s.ramp_s)
      throw std::invalid_argument(at +
                                  "segment too short for its ramps (angle/height/speed change)");
    spans.push_back({t, t + duration});
    t += duration;
  }
  if (speed < 0.0) throw std::invalid_argument("ground speed must not be negative");
  if (climbs && (p.speed_mps < 1.0 || speed < 1.0))
    throw std::invalid_argument("climbs need a ground speed above 1 m/s");
  return spans;
}

double MotionProfile::DurationS() const {
  const std::vector<SegmentSpan> spans = SegmentSpans(*this);
  return spans.empty() ? 0.0 : spans.back().t1_s;
}

TrajectoryOutput GenerateTrajectory(const MotionProfile& profile, double imu_rate_hz,
                                    int truth_every) {
  if (truth_every < 1) throw std::invalid_argument("truth_every must be >= 1");
  if (!(imu_rate_hz > 0.0)) throw std::invalid_argument("imu rate_hz must be > 0");
  const Profile prof = Build(profile);
  const double duration = profile.DurationS();
  const TimeNs dt_ns = SecondsToNs(1.0 / imu_rate_hz);
  if (dt_ns % 4 != 0 || dt_ns <= 0)
    throw std::invalid_argument("imu rate gives a step not divisible by 4 ns");
  const long n = static_cast<long>(std::floor(duration * 1e9 / static_cast<double>(dt_ns) + 1e-9));
  if (n < 2) throw std::invalid_argument("profile shorter than two IMU steps");

  constexpr int kSub = 4;  // RK4 substeps per IMU step (Simpson needs an even number)
  const double h = NsToSeconds(dt_ns) / kSub;

  State y;
  y << units::DegToRad(profile.lat_deg), units::DegToRad(profile.lon_deg), profile.h_m,
      units::DegToRad(profile.heading_deg), profile.speed_mps;

  TrajectoryOutput out;
  out.truth.reserve(n / truth_every + 1);
  out.imu.reserve(n);
  TruthPoint node = Evaluate(prof, 0.0, y);
  out.truth.push_back(node);
  for (long k = 1; k <= n; ++k) {
    const TimeNs t0_ns = (k - 1) * dt_ns;
    Vec3 sum_w = node.w_ib_b, sum_f = node.f_ib_b;  // Simpson weights 1,4,2,4,1
    for (int j = 1; j <= kSub; ++j) {
      const double t = NsToSeconds(t0_ns) + (j - 1) * h;
      const State k1 = Derivative(prof, t, y);
      const State k2 = Derivative(prof, t + 0.5 * h, y + 0.5 * h * k1);
      const State k3 = Derivative(prof, t + 0.5 * h, y + 0.5 * h * k2);
      const State k4 = Derivative(prof, t + h, y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      const double tj = NsToSeconds(t0_ns) + j * h;
      node = Evaluate(prof, tj, y);
      const double w = (j == kSub) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
      sum_w += w * node.w_ib_b;
      sum_f += w * node.f_ib_b;
    }
    node.nav.t_ns = k * dt_ns;
    if (k % truth_every == 0) out.truth.push_back(node);
    ImuSample s;
    s.t_ns = k * dt_ns;
    s.dtheta_b = sum_w * h / 3.0;
    s.dvel_b = sum_f * h / 3.0;
    out.imu.push_back(s);
  }
  return out;
}

}  // namespace driftlab::sim
