#include "driftlab/ins/free_inertial.h"

#include <cmath>

#include "driftlab/ins/ins_runner.h"

namespace driftlab {

VelocityErrorStats ComputeStats(const std::vector<VelocityErrorSample>& dv) {
  VelocityErrorStats s;
  if (dv.empty()) return s;
  double se = 0.0, sn = 0.0;
  for (const auto& d : dv) {
    se += d.dv_e_mps * d.dv_e_mps;
    sn += d.dv_n_mps * d.dv_n_mps;
    s.max_e_mps = std::max(s.max_e_mps, std::abs(d.dv_e_mps));
    s.max_n_mps = std::max(s.max_n_mps, std::abs(d.dv_n_mps));
  }
  s.rms_e_mps = std::sqrt(se / dv.size());
  s.rms_n_mps = std::sqrt(sn / dv.size());
  return s;
}

namespace {

class Recorder : public InsObserver {
 public:
  Recorder(const Flight& f, FreeInertialResult* out, bool keep_nav)
      : out_(out), keep_nav_(keep_nav) {
    period_ns_ = static_cast<TimeNs>(std::llround(1e9 / f.ins.nav_rate_hz));
    next_ns_ = f.initial.t_ns;
    last_ns_ = f.imu.empty() ? f.initial.t_ns : f.imu.back().t_ns;
    if (keep_nav_) out_->nav.push_back(f.initial);
    next_ns_ += period_ns_;
    out_->velocity_error.reserve(f.gnss.size());
  }
  void OnImu(Strapdown& ins, const ImuSample& s) override {
    if (!keep_nav_) return;
    while (next_ns_ <= s.t_ns) {
      out_->nav.push_back(Interpolate(ins.previous_state(), ins.state(), next_ns_));
      next_ns_ += period_ns_;
    }
    if (s.t_ns == last_ns_ && out_->nav.back().t_ns != s.t_ns) out_->nav.push_back(ins.state());
  }
  void OnGnss(Strapdown&, const GnssSample& g, const NavState& at) override {
    out_->velocity_error.push_back({g.t_ns, at.v_n.x() - g.v_n.x(), at.v_n.y() - g.v_n.y()});
  }

 private:
  FreeInertialResult* out_;
  bool keep_nav_;
  TimeNs period_ns_, next_ns_, last_ns_;
};

}  // namespace

FreeInertialResult RunFreeInertial(const Flight& flight, const Vec3& drift_b, bool keep_nav) {
  FreeInertialResult out;
  Strapdown ins(flight.initial);
  ins.SetGyroDrift(drift_b);
  Recorder rec(flight, &out, keep_nav);
  RunInertial(flight, ins, &rec);
  out.stats = ComputeStats(out.velocity_error);
  return out;
}

}  // namespace driftlab
