#include "driftlab/ins/ins_runner.h"

#include "driftlab/core/earth.h"

namespace driftlab {

NavState Interpolate(const NavState& a, const NavState& b, TimeNs t_ns) {
  const TimeNs span = b.t_ns - a.t_ns;
  const double u = span > 0 ? static_cast<double>(t_ns - a.t_ns) / static_cast<double>(span) : 1.0;
  NavState s;
  s.t_ns = t_ns;
  s.lat_rad = a.lat_rad + u * (b.lat_rad - a.lat_rad);
  s.lon_rad = a.lon_rad + u * (b.lon_rad - a.lon_rad);
  s.h_m = a.h_m + u * (b.h_m - a.h_m);
  s.v_n = a.v_n + u * (b.v_n - a.v_n);
  s.q_n_b = a.q_n_b.slerp(u, b.q_n_b);
  return s;
}

GnssSample AtImu(const GnssSample& gnss, const NavState& at, const Vec3& w_ib_b,
                 const Vec3& lever_arm_b_m) {
  const Mat3 C_n_b = at.C_n_b();
  const Vec3 w_in_n =
      earth::EarthRateN(at.lat_rad) + earth::TransportRateN(at.v_n, at.lat_rad, at.h_m);
  const Vec3 w_nb_b = w_ib_b - C_n_b.transpose() * w_in_n;
  GnssSample g = gnss;
  g.v_n -= C_n_b * w_nb_b.cross(lever_arm_b_m);
  g.h_m -= (C_n_b * lever_arm_b_m).z();
  return g;
}

void RunInertial(const Flight& flight, Strapdown& ins, InsObserver* observer) {
  ins.SetVerticalDamping(flight.ins.vertical, flight.ins.vertical_time_constant_s);
  size_t g = 0;
  const size_t n_gnss = flight.gnss.size();
  while (g < n_gnss && flight.gnss[g].t_ns <= ins.state().t_ns) ++g;
  const Vec3& arm = flight.model.lever_arm_b_m;
  const bool has_arm = arm.squaredNorm() > 0.0;
  for (const ImuSample& s : flight.imu) {
    const TimeNs t_prev = ins.state().t_ns;
    ins.Update(s);
    if (observer) observer->OnImu(ins, s);
    while (g < n_gnss && flight.gnss[g].t_ns <= s.t_ns) {
      const NavState at = Interpolate(ins.previous_state(), ins.state(), flight.gnss[g].t_ns);
      // The antenna is not at the IMU: every mismatch compares the IMU's velocity with the
      // antenna's taken back to the IMU (the same as v + C_n_b (w_nb_b x l) against the GNSS).
      const GnssSample gs =
          has_arm ? AtImu(flight.gnss[g], at, s.dtheta_b / DtSeconds(t_prev, s.t_ns), arm)
                  : flight.gnss[g];
      if (observer) observer->OnGnss(ins, gs, at);
      ins.SetHeightReference(gs.t_ns, gs.h_m, gs.v_n.z());
      ++g;
    }
  }
}

}  // namespace driftlab
