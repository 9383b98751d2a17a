#include "driftlab/solvers/refinement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "driftlab/core/earth.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/ins/strapdown.h"

namespace driftlab::solvers {

std::vector<ImuSample> CorrectedImu(const Flight& flight, const Vec3& drift_b,
                                    const Vec3& accel_bias_b) {
  std::vector<ImuSample> out;
  out.reserve(flight.imu.size() + 1);
  ImuSample first;
  first.t_ns = flight.initial.t_ns;  // opens the first interval
  out.push_back(first);
  TimeNs prev = flight.initial.t_ns;
  for (const ImuSample& s : flight.imu) {
    const double dt = DtSeconds(prev, s.t_ns);
    ImuSample c = s;
    c.dtheta_b -= drift_b * dt;
    c.dvel_b -= accel_bias_b * dt;
    out.push_back(c);
    prev = s.t_ns;
  }
  return out;
}

namespace {

// The mechanization's state at the navigation rate (as the free-inertial job samples it).
class NavRecorder : public InsObserver {
 public:
  NavRecorder(const Flight& f, const NavState& initial, std::vector<NavState>* out) : out_(out) {
    period_ns_ = static_cast<TimeNs>(std::llround(1e9 / f.ins.nav_rate_hz));
    next_ns_ = initial.t_ns + period_ns_;
    last_ns_ = f.imu.empty() ? initial.t_ns : f.imu.back().t_ns;
    out_->push_back(initial);
  }
  void OnImu(Strapdown& ins, const ImuSample& s) override {
    while (next_ns_ <= s.t_ns) {
      out_->push_back(Interpolate(ins.previous_state(), ins.state(), next_ns_));
      next_ns_ += period_ns_;
    }
    if (s.t_ns == last_ns_ && out_->back().t_ns != s.t_ns) out_->push_back(ins.state());
  }

 private:
  std::vector<NavState>* out_;
  TimeNs period_ns_, next_ns_, last_ns_;
};

// The factor graph's nodes: the mechanization with the final corrections, moved onto each
// smoothed node state as it passes the node's time (the step between nodes is the IMU's own).
class NodeFollower : public InsObserver {
 public:
  NodeFollower(const Flight& f, const std::vector<NavState>& nodes, std::vector<NavState>* out)
      : rec_(f, nodes.front(), out), nodes_(nodes) {}
  void OnImu(Strapdown& ins, const ImuSample& s) override {
    bool moved = false;
    NavState cur = ins.state();
    while (next_ < nodes_.size() && nodes_[next_].t_ns <= s.t_ns) {
      const NavState at = Interpolate(ins.previous_state(), cur, nodes_[next_].t_ns);
      const NavState& node = nodes_[next_];
      cur.q_n_b = (node.q_n_b * at.q_n_b.conjugate() * cur.q_n_b).normalized();
      cur.v_n += node.v_n - at.v_n;
      cur.lat_rad += node.lat_rad - at.lat_rad;
      cur.lon_rad += node.lon_rad - at.lon_rad;
      cur.h_m += node.h_m - at.h_m;
      moved = true;
      ++next_;
    }
    if (moved) ins.Reset(cur);
    rec_.OnImu(ins, s);
  }

 private:
  NavRecorder rec_;
  const std::vector<NavState>& nodes_;
  size_t next_ = 1;
};

std::vector<NavState> NodeTrajectory(const Flight& flight, const SmootherRun& run) {
  std::vector<NavState> nav;
  nav.reserve(static_cast<size_t>(flight.DurationS() * flight.ins.nav_rate_hz) + 2);
  Flight f = flight;
  f.initial = run.nodes.front();
  Strapdown ins(f.initial);
  ins.SetGyroDrift(run.drift_b);
  ins.SetAccelBias(run.accel_bias_b);
  NodeFollower follower(f, run.nodes, &nav);
  RunInertial(f, ins, &follower);
  return nav;
}

}  // namespace

std::vector<NavState> RefinedTrajectory(const Flight& flight, const SmootherRun& run) {
  if (!run.nodes.empty()) return NodeTrajectory(flight, run);
  const std::vector<SmoothedEpoch>& epochs = run.epochs;
  if (epochs.empty() || run.last_initial.size() < 5)
    throw std::invalid_argument("RefinedTrajectory: the smoother run holds no smoothed states");

  // The mechanization exactly as the last linearisation ran it.
  std::vector<NavState> nav;
  nav.reserve(static_cast<size_t>(flight.DurationS() * flight.ins.nav_rate_hz) + 2);
  Flight f = flight;  // only for the initial state the runner starts from
  f.initial = run.applied_initial;
  Strapdown ins(run.applied_initial);
  ins.SetGyroDrift(run.applied_drift_b);
  ins.SetAccelBias(run.applied_accel_bias_b);
  NavRecorder rec(f, run.applied_initial, &nav);
  RunInertial(f, ins, &rec);

  // Smoothed errors at the initial time and every epoch, and the position error
  // dp_EN(t_k) = int_t0^t_k dV dt (trapezoid).
  std::vector<TimeNs> t(epochs.size() + 1);
  std::vector<Eigen::Matrix<double, 5, 1>> e(t.size());
  std::vector<Eigen::Vector2d> dp(t.size(), Eigen::Vector2d::Zero());
  t[0] = run.t0_ns;
  e[0] = run.last_initial.head<5>();
  for (size_t k = 0; k < epochs.size(); ++k) {
    t[k + 1] = epochs[k].t_ns;
    e[k + 1] = epochs[k].e;
    dp[k + 1] = dp[k] + 0.5 * DtSeconds(t[k], t[k + 1]) * (e[k].head<2>() + e[k + 1].head<2>());
  }

  for (NavState& s : nav) {
    size_t j = std::upper_bound(t.begin(), t.end(), s.t_ns) - t.begin();  // t[j-1] <= t < t[j]
    Eigen::Matrix<double, 5, 1> ek;
    Eigen::Vector2d dpk;
    if (j == 0) {
      ek = e.front();
      dpk = dp.front();
    } else if (j >= t.size()) {
      ek = e.back();
      dpk = dp.back();
    } else {
      const double a = DtSeconds(t[j - 1], s.t_ns) / DtSeconds(t[j - 1], t[j]);
      ek = (1.0 - a) * e[j - 1] + a * e[j];
      dpk = (1.0 - a) * dp[j - 1] + a * dp[j];
    }
    Strapdown corr(s);  // the mechanization's own convention for removing Phi and dV
    corr.Correct(ek.segment<3>(kPhiE), Vec3(ek(kDVE), ek(kDVN), 0.0));
    NavState r = corr.state();
    const earth::Radii R = earth::RadiiAt(s.lat_rad);
    r.lat_rad -= dpk.y() / (R.R_M + s.h_m);
    r.lon_rad -= dpk.x() / ((R.R_N + s.h_m) * std::cos(s.lat_rad));
    s = r;
  }
  return nav;
}

}  // namespace driftlab::solvers
