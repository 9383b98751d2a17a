// Drives the mechanization over a flight: every IMU record in order, and at every GNSS time of
// validity the INS state interpolated to that instant. Estimators observe (and may act on) the
// mechanization through InsObserver, so all of them share one loop.
#pragma once

#include "driftlab/core/flight.h"
#include "driftlab/ins/strapdown.h"

namespace driftlab {

class InsObserver {
 public:
  virtual ~InsObserver() = default;
  /// After the mechanization integrated `sample`.
  virtual void OnImu(Strapdown& /*ins*/, const ImuSample& /*sample*/) {}
  /// At a GNSS time of validity, with the INS state interpolated to it.
  virtual void OnGnss(Strapdown& /*ins*/, const GnssSample& /*gnss*/,
                      const NavState& /*ins_at_validity*/) {}
};

/// Linear interpolation of position and velocity, slerp of attitude; t_ns in [a.t_ns, b.t_ns].
NavState Interpolate(const NavState& a, const NavState& b, TimeNs t_ns);

/// The GNSS sample taken from the antenna back to the IMU: velocity minus C_n_b (w_nb_b x l),
/// height minus the vertical of C_n_b l (l = flight.model.lever_arm_b_m, body RFU, m).
GnssSample AtImu(const GnssSample& gnss, const NavState& at, const Vec3& w_ib_b,
                 const Vec3& lever_arm_b_m);

/// Configure the vertical channel from the options and run over all IMU records. The vertical
/// channel (if damped) takes its height reference from each GNSS epoch once it is reached.
/// Observers see each GNSS sample at the IMU (AtImu) when the flight declares a lever arm.
void RunInertial(const Flight& flight, Strapdown& ins, InsObserver* observer);

}  // namespace driftlab
