// Method 1: the Kalman filter drift estimator (the paper's first method; docs/design.md
// section 5.1).
//
// State x = [dVE, dVN, PhiE, PhiN, PhiUP, wx, wy, wz (, bx, by)] (ins/error_model.h), measurement
// z = V_INS - V_GNSS (E, N) at each GNSS time of validity (the paper's eq. 2). Open or closed
// loop, prediction through outages, chi-square gating, RTS pass: see kalman_track.h. Options are
// handed to the constructor (kalman_options.h; io/ reads them from the `kalman:` section); the
// default is the closed loop, which keeps the linearisation valid on the hour-long helicopter
// flight (see docs/math/kalman.md).
//
// name() is "kalman" (filtered history, final filtered estimate) or, constructed with
// smooth = true, "kalman_rts" (RTS-smoothed history; for constant drifts its final value is the
// filter's final value and the smoothed history is flat at it).
#pragma once

#include <string>

#include "driftlab/estimators/estimator.h"
#include "driftlab/estimators/kalman_options.h"

namespace driftlab {

class KalmanEstimator : public DriftEstimator {
 public:
  explicit KalmanEstimator(const KalmanOptions& options, bool smooth = false)
      : options_(options), smooth_(smooth) {}
  std::string name() const override { return smooth_ ? "kalman_rts" : "kalman"; }
  /// Throws InputError if the options are invalid.
  DriftEstimate Run(const Flight& flight) override;
  const KalmanOptions& options() const { return options_; }

 private:
  KalmanOptions options_;
  bool smooth_;
};

}  // namespace driftlab
