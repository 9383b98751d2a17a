// Compensation estimation (method 2, the paper's eq. 3; docs/design.md section 5.2): negative
// feedback of the velocity mismatch dV = V_INS - V_GNSS (E, N, at each GNSS time of validity)
// inside the mechanization, through Strapdown::SetFeedback:
//   f_c_n = [-K1 dVE, -K1 dVN, 0]      added to the specific force in the velocity update,
//   w_c_n = [-K2 dVN,  K2 dVE, 0]      added to w_in_n in the attitude update,
// K2 = K1^2 / (2 g). With Phi' = -w_in_n x Phi - C_n_b drift_b + w_c_n and
// dV' = f_n x Phi + f_c_n (docs/conventions.md) each horizontal channel closes as
//   dV'' + K1 dV' + g (K2 + 1/R) dV = g (C_n_b drift_b)_{N or -E},
// damping K1 / (2 sqrt(g K2)) = 1/sqrt(2), envelope time constant 2 / K1, and in steady state
// w_c_n -> (C_n_b drift_b)_{E,N}: the drift estimate is drift_b = P^T w_c_n with P = C_n_b
// (projection: full) or the level-flight Rz(-H) (projection: heading_only). z is not seen.
//
// Between GNSS epochs the last feedback is held. In manoeuvres (ManoeuvreDetector) and GNSS
// outages the loop opens: no new GNSS feedback (the paper's K1 = 0); by default both feedbacks
// are held at what the loop had settled to, the rate as the body-frame estimate rotated with the
// attitude (open_loop: hold; also zero and the literal k1_zero, CompensationOptions). No
// estimate is produced there (NaN gaps in the history). The final estimate is the mean of
// P^T w_c_n over the closed-loop epochs at least settle_s after the loop last closed, with a
// batch-means standard error (the samples are strongly correlated).
#pragma once

#include <string>

#include "driftlab/estimators/compensation_options.h"
#include "driftlab/estimators/estimator.h"

namespace driftlab {

class CompensationEstimator : public DriftEstimator {
 public:
  explicit CompensationEstimator(const CompensationOptions& options) : options_(options) {}
  std::string name() const override { return "compensation"; }
  /// Throws InputError if the options are invalid.
  DriftEstimate Run(const Flight& flight) override;
  const CompensationOptions& options() const { return options_; }

 private:
  CompensationOptions options_;
};

/// K2 = K1^2 / (2 g), 1/m: the rate-feedback gain that gives the loop a damping of 1/sqrt(2).
double CompensationK2(double k1_per_s, double gravity_mps2);

}  // namespace driftlab
