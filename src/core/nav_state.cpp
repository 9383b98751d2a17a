#include "driftlab/core/nav_state.h"

namespace driftlab {

EulerAngles NavState::euler() const { return EulerFromDcm(C_n_b()); }

NavState MakeNavState(TimeNs t_ns, double lat_rad, double lon_rad, double h_m, const Vec3& v_n,
                      const EulerAngles& att) {
  NavState s;
  s.t_ns = t_ns;
  s.lat_rad = lat_rad;
  s.lon_rad = lon_rad;
  s.h_m = h_m;
  s.v_n = v_n;
  s.q_n_b = Quat(DcmFromEuler(att)).normalized();
  return s;
}

}  // namespace driftlab
