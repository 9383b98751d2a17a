// Mechanization throughput: IMU samples per second, single thread.
#include <benchmark/benchmark.h>

#include "driftlab/ins/strapdown.h"
#include "driftlab/sim/trajectory.h"

namespace {

void BM_StrapdownUpdate(benchmark::State& state) {
  driftlab::sim::MotionProfile p;
  p.lat_deg = 55.75;
  p.lon_deg = 37.62;
  p.h_m = 600.0;
  p.speed_mps = 50.0;
  driftlab::sim::Segment turn;
  turn.type = driftlab::sim::Segment::Type::kTurn;
  turn.angle_deg = 180.0;
  p.segments = {turn};
  const auto traj = driftlab::sim::GenerateTrajectory(p, 100.0, 1000);
  driftlab::NavState s0 = traj.truth.front().nav;
  for (auto _ : state) {
    driftlab::Strapdown ins(s0);
    for (const auto& s : traj.imu) ins.Update(s);
    benchmark::DoNotOptimize(ins.state());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(traj.imu.size()));
}
BENCHMARK(BM_StrapdownUpdate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
