// The chi-square gate with a lock-out limit. A filter whose INS has run away from the GNSS sees
// every innovation beyond the gate; gating them all, it coasts on with a covariance that
// believes it and never recovers (on the bundled MEMS flights the closed-loop filter gated
// 80-84 % of the X-8's and Thor's epochs). After `max_lockout_s` of consecutive rejections (at
// least three) the next measurement is taken ungated, and the filters add their prior
// covariance back to P first. Isolated outliers never form such a run; a GNSS outage adds no
// rejection.
#pragma once

#include "driftlab/core/time.h"

namespace driftlab {

class GateLockout {
 public:
  /// gate_chi2: the NIS gate (infinity: no gate); max_lockout_s <= 0: never force.
  GateLockout(double gate_chi2, double max_lockout_s);

  /// Whether a measurement at t_ns ends a lock-out (it is then taken ungated).
  bool LockedOut(TimeNs t_ns) const;
  /// The gate to apply to a measurement at t_ns.
  double GateAt(TimeNs t_ns) const;
  /// What happened to the measurement at t_ns (used: applied, whether gated or forced).
  void Record(TimeNs t_ns, bool used);

  long forced_updates() const { return forced_; }

 private:
  double gate_chi2_;
  double max_lockout_s_;
  bool in_run_ = false;  ///< inside a run of consecutive rejections
  TimeNs run_start_ns_ = 0;
  int run_length_ = 0;  ///< rejections in the run
  long forced_ = 0;
};

}  // namespace driftlab
