// Ten hours of flight: the DCM stays orthonormal, and the filter's covariance stays symmetric
// positive definite all the way.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "driftlab/core/units.h"
#include "driftlab/estimators/linear_kalman.h"
#include "driftlab/ins/ins_runner.h"
#include "driftlab/ins/linearized_flight.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

sim::Scenario TenHours() {
  sim::Scenario sc = test::HeliScenario();
  const auto hour = sc.profile.segments;
  for (int h = 1; h < 10; ++h)
    sc.profile.segments.insert(sc.profile.segments.end(), hour.begin(), hour.end());
  sc.imu.rate_hz = 10;  // ten hours at 10 Hz: 360,000 records, as many as the helicopter hour
  sc.gnss.rate_hz = 1;
  return sc;
}

class OrthonormalityProbe : public InsObserver {
 public:
  void OnImu(Strapdown& ins, const ImuSample&) override {
    worst = std::max(worst, OrthonormalityError(ins.state().C_n_b()));
    ++steps;
  }
  double worst = 0.0;
  long steps = 0;
};

TEST(LongFlight, TenHoursKeepTheDcmOrthonormalAndTheCovariancePositiveDefinite) {
  const sim::Scenario sc = TenHours();
  ASSERT_NEAR(sc.profile.DurationS(), 36000.0, 1e-6);
  const Flight flight = sim::ToFlight(sim::Simulate(sc, {}));

  Strapdown ins(flight.initial);
  ins.SetGyroDrift(*flight.truth_drift_b);
  OrthonormalityProbe probe;
  RunInertial(flight, ins, &probe);
  EXPECT_EQ(probe.steps, 360000);
  EXPECT_LT(probe.worst, 1e-12);

  LinearizeOptions lo;
  lo.initial = flight.initial;
  lo.drift_b = *flight.truth_drift_b;  // linearise near the truth: open loop holds for 10 h
  lo.propagation_interval_s = 1.0;
  lo.model.arw_rad_per_sqrt_s = 0.005 * units::kDegPerSqrtHourToRadPerSqrtSec;
  lo.model.vrw_mps_per_sqrt_s = 0.01 * units::kMpsPerSqrtHourToMpsPerSqrtSec;
  const LinearizedFlight lin = Linearize(flight, lo);
  const int n = lin.num_states();
  ErrMat P0 = ErrMat::Zero(n, n);
  P0.diagonal() << 0.1, 0.1, 1e-3, 1e-3, 1e-2,
      Vec3::Constant(3.0 * units::kDegPerHourToRadPerSec).array().square();
  P0(0, 0) = P0(1, 1) = 0.01;
  P0(2, 2) = P0(3, 3) = 1e-6;
  P0(4, 4) = 1e-4;
  const LinearKalmanResult r = RunLinearKalman(lin, ErrVec::Zero(n), P0, {});
  ASSERT_EQ(r.P_filt.size(), lin.epochs.size());
  double worst_asym = 0.0;
  int not_pd = 0;
  for (const auto* Ps : {&r.P_filt, &r.P_smooth}) {
    for (const ErrMat& P : *Ps) {
      worst_asym =
          std::max(worst_asym, (P - P.transpose()).cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff());
      if (Eigen::LLT<ErrMat>(P).info() != Eigen::Success) ++not_pd;
    }
  }
  EXPECT_LT(worst_asym, 1e-12);
  EXPECT_EQ(not_pd, 0);
  // Ten hours of updates shrink the drift sigmas far below their prior.
  EXPECT_LT(std::sqrt(r.P_filt.back()(kDriftX, kDriftX)), 0.01 * units::kDegPerHourToRadPerSec);
}

}  // namespace
}  // namespace driftlab
