#include "driftlab/estimators/gate_lockout.h"

#include <limits>

namespace driftlab {

namespace {
// Two outliers around an outage are not a lock-out.
constexpr int kMinRunLength = 3;
}  // namespace

GateLockout::GateLockout(double gate_chi2, double max_lockout_s)
    : gate_chi2_(gate_chi2), max_lockout_s_(max_lockout_s) {}

bool GateLockout::LockedOut(TimeNs t_ns) const {
  return in_run_ && max_lockout_s_ > 0.0 && run_length_ >= kMinRunLength &&
         DtSeconds(run_start_ns_, t_ns) > max_lockout_s_;
}

double GateLockout::GateAt(TimeNs t_ns) const {
  return LockedOut(t_ns) ? std::numeric_limits<double>::infinity() : gate_chi2_;
}

void GateLockout::Record(TimeNs t_ns, bool used) {
  if (used) {
    if (LockedOut(t_ns)) ++forced_;
    in_run_ = false;
  } else if (!in_run_) {
    in_run_ = true;
    run_start_ns_ = t_ns;
    run_length_ = 1;
  } else {
    ++run_length_;
  }
}

}  // namespace driftlab
