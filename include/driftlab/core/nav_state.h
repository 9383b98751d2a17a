// The navigation solution and the IMU sample it is integrated from.
#pragma once

#include "driftlab/core/rotation.h"
#include "driftlab/core/time.h"

namespace driftlab {

/// One IMU record: the plain integrals of the body-frame (RFU) angular rate and specific force
/// over (previous t_ns, t_ns].
struct ImuSample {
  TimeNs t_ns = 0;
  Vec3 dtheta_b = Vec3::Zero();  ///< rad
  Vec3 dvel_b = Vec3::Zero();    ///< m/s
};

/// Position (geodetic WGS-84), velocity (ENU) and attitude C_n_b (as a Hamilton quaternion).
struct NavState {
  TimeNs t_ns = 0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
  Vec3 v_n = Vec3::Zero();  ///< [v_E, v_N, v_U], m/s
  Quat q_n_b = Quat::Identity();

  Mat3 C_n_b() const { return q_n_b.toRotationMatrix(); }
  EulerAngles euler() const;
};

NavState MakeNavState(TimeNs t_ns, double lat_rad, double lon_rad, double h_m, const Vec3& v_n,
                      const EulerAngles& att);

}  // namespace driftlab
