// The linear error model (ins/error_model.h) against nonlinear perturbed-minus-nominal
// integration: two mechanizations step in lockstep over the same perfect IMU record, one from
// the true initial state with exact gyros, one with initial attitude/velocity errors and gyro
// drifts; their difference is compared with x_k = A_k x_{k-1} propagated along the perturbed
// run (as the filter does). The model is horizontal (dV_U = 0), so the vertical channel of the
// perturbed run is held at the nominal one.
#include "driftlab/ins/error_model.h"

#include <gtest/gtest.h>

#include "driftlab/core/units.h"
#include "driftlab/ins/linearized_flight.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

struct Perturbation {
  Vec3 dv0_n = Vec3::Zero();    // m/s
  Vec3 phi0_n = Vec3::Zero();   // rad, computed = (I - [Phi x]) true
  Vec3 drift_b = Vec3::Zero();  // rad/s, measured = true + drift
};

// Relative error of the linear propagation over the first duration_s seconds, as
// max_t |linear - actual| / max_t |actual| for the horizontal velocity error vector [dVE, dVN]
// (first entry) and the attitude error vector [PhiE, PhiN, PhiUP] (second entry); sampled at 1 Hz.
// pin_position: also hold the perturbed latitude/longitude at the nominal ones (the 8-state
// model has no position error, so this isolates what it does model).
Eigen::Vector2d RelativeError(const Flight& flight, ErrorModelKind kind, const Perturbation& p,
                              double duration_s, bool pin_position, double* max_dv_mps = nullptr) {
  Strapdown nominal(flight.initial);
  NavState s0 = flight.initial;
  s0.v_n += p.dv0_n;
  s0.q_n_b = (QuatExp(-p.phi0_n) * s0.q_n_b).normalized();  // Exp(-Phi) ~ I - [Phi x]
  Strapdown perturbed(s0);
  perturbed.SetGyroDrift(-p.drift_b);  // the mechanization subtracts its correction

  ErrorModelOptions mo;
  mo.kind = kind;
  ErrorModelPropagator prop(mo, 0.1);
  ErrVec x = ErrVec::Zero(mo.num_states());
  x.segment<2>(kDVE) = p.dv0_n.head<2>();
  x.segment<3>(kPhiE) = p.phi0_n;
  x.segment<3>(kDriftX) = p.drift_b;

  Eigen::Vector2d max_a = Eigen::Vector2d::Zero(), max_d = max_a;
  TimeNs prev_ns = flight.initial.t_ns;
  for (const ImuSample& s : flight.imu) {
    if (DtSeconds(flight.initial.t_ns, s.t_ns) > duration_s + 1e-6) break;
    nominal.Update(s);
    perturbed.Update(s);
    // Hold the vertical channel (and optionally the position). Both runs are reset every step
    // so that they integrate alike (a reset drops the mid-step extrapolation memory).
    NavState ps = perturbed.state();
    const NavState& ns = nominal.state();
    ps.h_m = ns.h_m;
    ps.v_n.z() = ns.v_n.z();
    if (pin_position) {
      ps.lat_rad = ns.lat_rad;
      ps.lon_rad = ns.lon_rad;
    }
    perturbed.Reset(ps);
    nominal.Reset(ns);
    prop.AddImuStep(perturbed, DtSeconds(prev_ns, s.t_ns));
    prev_ns = s.t_ns;
    if (s.t_ns % 1000000000LL != 0) continue;
    ErrMat A, Qd;
    prop.Take(perturbed, &A, &Qd);
    x = A * x;
    const Eigen::Vector2d dv = (perturbed.state().v_n - nominal.state().v_n).head<2>();
    // C_pert C_nom^T = I - [Phi x].
    const Vec3 phi = -LogSO3(perturbed.state().C_n_b() * nominal.state().C_n_b().transpose());
    max_a = max_a.cwiseMax(Eigen::Vector2d(dv.norm(), phi.norm()));
    max_d = max_d.cwiseMax(
        Eigen::Vector2d((dv - x.segment<2>(kDVE)).norm(), (phi - x.segment<3>(kPhiE)).norm()));
  }
  if (max_dv_mps) *max_dv_mps = max_a(0);
  return max_d.cwiseQuotient(max_a);
}

class ErrorModelVsNonlinear : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::Scenario sc = test::HeliScenario();
    sc.imu.rate_hz = 50.0;
    sc.profile.segments.resize(9);  // 33 minutes: four turns and the climb
    sim::SimulateOptions so;
    so.perfect_sensors = true;
    flight_ = new Flight(sim::ToFlight(sim::Simulate(sc, so)));
  }
  static void TearDownTestSuite() { delete flight_; }
  static Flight* flight_;

  // Small errors of every kind at once: 0.06 m/s, 1-1.5 arcmin of tilt, 3 arcmin of heading,
  // 0.2-0.3 deg/h drifts; the velocity error grows to about 3 m/s within 30 min.
  static Perturbation Combined() {
    Perturbation p;
    p.dv0_n = Vec3(0.05, -0.04, 0.0);
    p.phi0_n = Vec3(3e-4, -4e-4, 9e-4);
    p.drift_b = Vec3(0.3, -0.25, 0.2) * units::kDegPerHourToRadPerSec;
    return p;
  }
};
Flight* ErrorModelVsNonlinear::flight_ = nullptr;

TEST_F(ErrorModelVsNonlinear, FullModelWithinOnePercentOver30Minutes) {
  ASSERT_GT(flight_->DurationS(), 1800.0);
  double max_dv = 0.0;
  const Eigen::Vector2d rel =
      RelativeError(*flight_, ErrorModelKind::kFull, Combined(), 1800.0, false, &max_dv);
  std::printf("full model, 30 min: relative error of dV %.4f, of Phi %.4f (max |dV| %.2f m/s)\n",
              rel(0), rel(1), max_dv);
  EXPECT_GT(max_dv, 1.0);  // the errors grew well beyond their initial size
  EXPECT_LT(rel(0), 0.01);
  EXPECT_LT(rel(1), 0.01);
}

TEST_F(ErrorModelVsNonlinear, PaperModelWithinFivePercentOver10Minutes) {
  const Eigen::Vector2d rel10 =
      RelativeError(*flight_, ErrorModelKind::kPaper, Combined(), 600.0, false);
  const Eigen::Vector2d rel30 =
      RelativeError(*flight_, ErrorModelKind::kPaper, Combined(), 1800.0, false);
  std::printf("paper model: relative error of dV %.4f (10 min) %.4f (30 min), of Phi %.4f %.4f\n",
              rel10(0), rel30(0), rel10(1), rel30(1));
  EXPECT_LT(rel10(0), 0.05);
  EXPECT_LT(rel10(1), 0.05);
  // Eq. 1 drops the Coriolis and transport terms of dV': over 30 min it misses the 1 % that the
  // full model meets (docs/design.md section 4 measured about 6 %).
  EXPECT_GT(rel30(0), 0.02);
}

// Each error source alone: what the full model leaves out is the position error (it has no
// position states; an error of ~1 km at 30 min moves w_ie by Omega dL). With the position held,
// each source alone is reproduced to 0.5 %; without, the drift-only case is ~1 %.
TEST_F(ErrorModelVsNonlinear, FullModelResidualIsThePositionCoupling) {
  const Perturbation all = Combined();
  Perturbation srcs[3];
  srcs[0].dv0_n = all.dv0_n;
  srcs[1].phi0_n = all.phi0_n;
  srcs[2].drift_b = all.drift_b;
  const char* names[3] = {"velocity", "attitude", "drift"};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d pinned =
        RelativeError(*flight_, ErrorModelKind::kFull, srcs[i], 1800.0, true);
    const Eigen::Vector2d free =
        RelativeError(*flight_, ErrorModelKind::kFull, srcs[i], 1800.0, false);
    std::printf("full model, %s only, 30 min: dV %.4f Phi %.4f (position held), dV %.4f Phi %.4f\n",
                names[i], pinned(0), pinned(1), free(0), free(1));
    EXPECT_LT(pinned(0), 0.005) << names[i];
    EXPECT_LT(pinned(1), 0.005) << names[i];
    EXPECT_GT(free(0), pinned(0)) << names[i];
  }
}

}  // namespace
}  // namespace driftlab
