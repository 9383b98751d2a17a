// The static method (method 4): the gyro drift from the stationary segments of the flight
// (ins/stationary_detector.h), with no GNSS in the estimate. At rest the gyros measure the
// Earth's rate and their drift: drift_b = mean(w_ib_b) - C_b_n w_ie_n over each segment.
//
// - Attitude for the Earth rate: the tilt from the mean specific force (levelling); the heading
//   is the flight's initial heading in a segment that starts at the initial state (the vehicle
//   has not moved), else unknown: only the vertical part Omega sin(lat) of the Earth rate is
//   removed and the horizontal part Omega cos(lat), of unknown direction, goes into the sigma.
// - Sigma of the mean rate: batch means over 1-s blocks (engine vibration and quantisation make
//   the samples correlated over a fraction of a second; a white-noise formula would be
//   optimistic), never below the flight model's ARW over the segment, ARW / sqrt(T).
// - Several segments are combined by their inverse variances. Segments that disagree beyond
//   their sigmas (chi-square at 1 %: warm-up or turn-on drift, or a drift that is not constant)
//   are reported, and the combined sigma is scaled by the Birge ratio sqrt(chi2 / dof).
#pragma once

#include <string>
#include <vector>

#include "driftlab/estimators/estimator.h"

namespace driftlab {

/// One segment's estimate.
struct StaticSegmentEstimate {
  TimeNs from_ns = 0, to_ns = 0;
  Vec3 drift_b = Vec3::Zero();  ///< rad/s
  Vec3 sigma_b = Vec3::Zero();  ///< rad/s
  bool heading_known = false;
};

class StaticEstimator : public DriftEstimator {
 public:
  std::string name() const override { return "static"; }
  /// A flight without a stationary segment gives no estimate (NaN on every axis) and says so.
  DriftEstimate Run(const Flight& flight) override;
};

/// One segment's drift and sigma (exposed for the tests).
StaticSegmentEstimate EstimateStaticSegment(const Flight& flight, TimeNs from_ns, TimeNs to_ns);

/// The estimate of every stationary segment of the flight (DetectStationarySegments), in time
/// order; a segment without an estimate has NaN drifts.
std::vector<StaticSegmentEstimate> EstimateStaticSegments(const Flight& flight);

/// The sigma of a segment's drift along the unit body direction u_b (its axes independent).
double SigmaAlong(const StaticSegmentEstimate& segment, const Vec3& u_b);

}  // namespace driftlab
