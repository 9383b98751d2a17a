// Method 1: the Kalman filter drift estimator (the paper's first method; DESIGN section 5.1).
//
// State x = [dVE, dVN, PhiE, PhiN, PhiUP, wx, wy, wz (, bx, by)] (ins/error_model.h), measurement
// z = V_INS - V_GNSS (E, N) at each GNSS time of validity (the paper's eq. 2). Open or closed
// loop, prediction through outages, chi-square gating, RTS pass: see kalman_track.h. Options come
// from the flight's `kalman:` section (kalman_options.h); the default is the closed loop, which
// keeps the linearisation valid on the hour-long helicopter flight (see docs/math/kalman.md).
//
// name() is "kalman" (filtered history, final filtered estimate) or, constructed with
// smooth = true, "kalman_rts" (RTS-smoothed history; for constant drifts its final value is the
// filter's final value and the smoothed history is flat at it).
#pragma once

#include <string>

#include "driftlab/estimators/estimator.h"

namespace driftlab {

class KalmanEstimator : public DriftEstimator {
 public:
  explicit KalmanEstimator(bool smooth = false) : smooth_(smooth) {}
  std::string name() const override { return smooth_ ? "kalman_rts" : "kalman"; }
  DriftEstimate Run(const Flight& flight) override;

 private:
  bool smooth_;
};

}  // namespace driftlab
