#include "driftlab/ins/linearized_flight.h"

#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

// Noise-free flight with a known drift: the linear system driven from x0 = [0, drift] predicts
// the collected mismatches z_k, and a GNSS outage gives prediction-only epochs.
TEST(LinearizedFlight, TransitionsReproduceTheMismatchesOfAKnownDrift) {
  sim::Scenario sc = test::HeliScenario();
  sc.profile.segments.resize(6);  // the first ~26 minutes: two turns and the climb
  sc.imu.gyro_drift_deg_per_h = Vec3(0.3, -0.2, 0.1);
  sc.imu.arw_deg_per_sqrt_h = 0.0;
  sc.imu.vrw_mps_per_sqrt_h = 0.0;
  sc.gnss.sigma_v_mps = 1e-9;
  sc.gnss.sigma_pos_m = 1e-9;
  sc.gnss.outages = {{600.0, 120.0}};
  const sim::SimOutput sim = sim::Simulate(sc, {});
  const Flight flight = sim::ToFlight(sim);

  LinearizeOptions o;
  o.initial = flight.initial;
  const LinearizedFlight lin = Linearize(flight, o);
  ErrVec x = ErrVec::Zero(lin.num_states());
  x.segment<3>(kDriftX) = sim.drift_b;
  double max_z = 0.0, max_diff = 0.0;
  int predictions_in_outage = 0;
  for (size_t k = 0; k < lin.epochs.size(); ++k) {
    const LinearizedEpoch& e = lin.epochs[k];
    x = lin.A(k) * x;
    const double t = NsToSeconds(e.t_ns);
    if (!e.has_measurement) {
      if (t > 600.0 && t < 720.0) ++predictions_in_outage;
      continue;
    }
    max_z = std::max(max_z, e.z.norm());
    max_diff = std::max(max_diff, (e.z - x.head<2>()).norm());
  }
  std::printf("max |z| %.3f m/s, max linear-model mismatch %.4f m/s\n", max_z, max_diff);
  EXPECT_GT(max_z, 0.5);
  EXPECT_LT(max_diff, 0.01 * max_z);
  EXPECT_GE(predictions_in_outage, 110);  // one per second through the 120 s outage
  EXPECT_EQ(lin.epochs.size() - predictions_in_outage, flight.gnss.size() + 0u);
}

}  // namespace
}  // namespace driftlab
