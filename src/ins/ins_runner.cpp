#include "driftlab/ins/ins_runner.h"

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

void RunInertial(const Flight& flight, Strapdown& ins, InsObserver* observer) {
  ins.SetVerticalDamping(flight.ins.vertical, flight.ins.vertical_time_constant_s);
  size_t g = 0;
  const size_t n_gnss = flight.gnss.size();
  while (g < n_gnss && flight.gnss[g].t_ns <= ins.state().t_ns) ++g;
  for (const ImuSample& s : flight.imu) {
    ins.Update(s);
    if (observer) observer->OnImu(ins, s);
    while (g < n_gnss && flight.gnss[g].t_ns <= s.t_ns) {
      const GnssSample& gs = flight.gnss[g];
      const NavState at = Interpolate(ins.previous_state(), ins.state(), gs.t_ns);
      if (observer) observer->OnGnss(ins, gs, at);
      ins.SetHeightReference(gs.t_ns, gs.h_m, gs.v_n.z());
      ++g;
    }
  }
}

}  // namespace driftlab
