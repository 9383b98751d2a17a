// Trajectory generator (docs/design.md section 7): a motion profile of straight legs, coordinated
// turns, climbs and speed changes, integrated with RK4 at a fraction of the IMU step, and the exact
// body rates and specific forces along it, integrated to IMU increments with Simpson's rule.
//
// Kinematics: horizontal ground speed V, track psi, vertical speed v_u. No wind, no sideslip, no
// angle of attack: heading = track, pitch = atan2(v_u, V), roll = atan(V psi' / g0)
// (coordinated turn). Every rate (turn rate, longitudinal acceleration, vertical speed) switches
// on and off with raised-cosine ramps, so the attitude is continuously differentiable.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/nav_state.h"

namespace driftlab::sim {

struct Segment {
  enum class Type { kStraight, kTurn, kClimb, kSpeed };
  Type type = Type::kStraight;
  double duration_s = 0.0;  ///< straight legs; derived for the others
  double angle_deg = 0.0;   ///< turn: signed, > 0 turns right (clockwise from above)
  double rate_deg_s = 3.0;  ///< turn: magnitude of the turn rate
  double height_m = 0.0;    ///< climb: signed height change
  double rate_mps = 5.0;    ///< climb: magnitude of the vertical speed
  double to_mps = 0.0;      ///< speed: target ground speed
  double accel_mps2 = 0.5;  ///< speed: magnitude of the acceleration
  double ramp_s = 5.0;      ///< raised-cosine ramp at each end of a rate change
};

struct MotionProfile {
  double lat_deg = 0.0, lon_deg = 0.0, h_m = 0.0;
  double speed_mps = 0.0;
  double heading_deg = 0.0;
  std::vector<Segment> segments;
  /// Total duration of all segments, s.
  double DurationS() const;
};

/// When a segment starts and ends, s from the start of the profile.
struct SegmentSpan {
  double t0_s = 0.0, t1_s = 0.0;
};

/// The span of each segment (the durations the generator derives for turns, climbs and speed
/// changes). Throws std::invalid_argument on a segment the generator cannot fly.
std::vector<SegmentSpan> SegmentSpans(const MotionProfile& profile);

/// Exact kinematic truth at one instant, with the body-frame rate and specific force.
struct TruthPoint {
  NavState nav;
  Vec3 w_ib_b = Vec3::Zero();  ///< rad/s
  Vec3 f_ib_b = Vec3::Zero();  ///< m/s^2
};

struct TrajectoryOutput {
  std::vector<TruthPoint> truth;  ///< at t = 0, n dt, 2 n dt, ... (every n-th IMU epoch)
  std::vector<ImuSample> imu;     ///< error-free increments over (t_{k-1}, t_k], k >= 1
};

/// Integrate the profile at the IMU rate, keeping the truth at every `truth_every`-th IMU epoch.
/// Throws std::invalid_argument on a bad profile.
TrajectoryOutput GenerateTrajectory(const MotionProfile& profile, double imu_rate_hz,
                                    int truth_every = 1);

}  // namespace driftlab::sim
