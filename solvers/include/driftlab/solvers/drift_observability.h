// Which drift directions a flight determined, how well, and what in the flight excited them:
// the eigen-decomposition of the drift block's information (error states and accelerometer
// biases marginalised), beside simple measures of the flight's manoeuvres, in human words.
//
// Why manoeuvres matter (error_model.h): a horizontal drift tilts the platform and the tilt
// shows at once in the velocity error (dV' = f x Phi ~ g Phi); a vertical drift turns into a
// heading error PhiUP, which reaches the velocity only through f_n x Phi with horizontal
// specific force (turns, speed changes) or, slowly, through the Earth rate (-w_in x Phi). And in
// straight flight a heading error looks like an east-axis drift of Omega cos(lat) PhiUP.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/core/rotation.h"
#include "driftlab/ins/linearized_flight.h"

namespace driftlab::solvers {

/// The manoeuvres of a flight, measured from its GNSS velocity and the INS attitude.
struct FlightExcitation {
  double duration_s = 0.0;
  double schuler_periods = 0.0;     ///< duration / 84.4 min
  int turns = 0;                    ///< intervals of |heading rate| > 1 deg/s lasting >= 5 s
  double heading_change_deg = 0.0;  ///< total |heading change| in those turns
  double max_turn_rate_deg_s = 0.0;
  double min_speed_mps = 0.0, max_speed_mps = 0.0;  ///< horizontal GNSS speed
  double max_horizontal_accel_mps2 = 0.0;           ///< from 1 s GNSS velocity differences
  double accelerating_s = 0.0;  ///< time with horizontal acceleration > 0.3 m/s^2
};

/// t_ns, heading_rad: the INS heading at the epochs (from the linearisation).
FlightExcitation MeasureExcitation(const Flight& flight, const std::vector<TimeNs>& t_ns,
                                   const std::vector<double>& heading_rad);

/// Heading clockwise from north of the body Y axis, rad.
double HeadingOf(const Mat3& C_n_b);

struct DriftDirection {
  Vec3 axis_b = Vec3::Zero();  ///< unit eigenvector, body RFU, largest component positive
  double sigma_radps = 0.0;    ///< 1-sigma along it (infinity: undetermined)
  double prior_share = 0.0;    ///< share of its information that came from the drift prior
  /// kWell; kWeak: sigma > 3 x the best direction's; kPriorLimited: > 50 % of its information
  /// from the drift prior; kUndetermined: sigma > 100 x the best, or no information at all.
  enum class Status { kWell, kWeak, kPriorLimited, kUndetermined } status = Status::kWell;
  bool numerically_singular = false;  ///< information <= 1e-10 of the largest: rank deficient
};

struct DriftObservability {
  std::array<DriftDirection, 3> directions;  ///< best determined first
  bool rank_deficient = false;
  FlightExcitation excitation;
  std::vector<std::string> lines;  ///< the report, one sentence a line
};

/// info: drift information (3 x 3, rad/s units, prior included); info_prior: the drift prior's
/// part of it (zero if none).
DriftObservability AnalyseDriftObservability(const Eigen::Matrix3d& info,
                                             const Eigen::Matrix3d& info_prior,
                                             const FlightExcitation& excitation);

/// "body x (right)", "body z (up)" or "0.71 x + 0.70 z" for a mixed direction.
std::string DescribeBodyDirection(const Vec3& axis_b);

}  // namespace driftlab::solvers
