// gnss.latency_s: auto on a simulated flight with a 0.7 s latency, through the files a user has.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_util.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/simulation_files.h"
#include "driftlab/sim/simulator.h"
#include "test_util.h"

namespace driftlab {
namespace {

/// The 20-minute helicopter flight at 5 Hz GNSS with `latency_s`, its flight file saying
/// latency_s: auto.
io::FlightSetup AutoLatencyFlight(double latency_s, const test::TempDir& dir) {
  sim::Scenario sc = test::TwentyMinuteHeli(5.0);
  sc.gnss.latency_s = latency_s;
  io::WriteSimulation(sim::Simulate(sc, {3}), dir.path().string());
  std::string y = test::ReadFileText(dir / "flight.yaml");
  const size_t at = y.find("latency_s: ");
  EXPECT_NE(at, std::string::npos);
  const size_t end = y.find_first_of(",}\n", at);
  y.replace(at, end - at, "latency_s: auto");
  std::ofstream(dir / "flight.yaml") << y;
  return io::LoadFlightSetup(dir / "flight.yaml");
}

TEST(GnssLatency, AutoFindsSevenTenthsOfASecondWithinItsSigma) {
  test::TempDir dir("latency_auto");
  const io::FlightSetup s = AutoLatencyFlight(0.7, dir);
  const Flight& f = s.flight;
  std::printf("latency: %.4f +/- %.4f s (%s)\n", f.gnss_latency_s, f.gnss_latency_sigma_s,
              f.gnss_latency_source.c_str());
  EXPECT_EQ(f.gnss_latency_source, "auto");
  EXPECT_NEAR(f.gnss_latency_s, 0.70, 0.05);
  EXPECT_GT(f.gnss_latency_sigma_s, 0.0);
  EXPECT_LT(f.gnss_latency_sigma_s, 0.05);
  EXPECT_LT(std::abs(f.gnss_latency_s - 0.7), 3.0 * f.gnss_latency_sigma_s);
  // Every GNSS epoch is at its time of validity: the logging time less the estimate.
  for (const GnssSample& g : f.gnss) ASSERT_EQ(g.t_ns, g.t_log_ns - SecondsToNs(f.gnss_latency_s));
  bool noted = false;
  for (const std::string& n : f.model.notes) noted |= n.find("gnss.latency_s: auto") == 0;
  EXPECT_TRUE(noted);
}

TEST(GnssLatency, AutoFindsNoLatencyWhereThereIsNone) {
  test::TempDir dir("latency_none");
  const io::FlightSetup s = AutoLatencyFlight(0.0, dir);
  EXPECT_NEAR(s.flight.gnss_latency_s, 0.0, 0.05);
  EXPECT_LT(std::abs(s.flight.gnss_latency_s), 3.0 * s.flight.gnss_latency_sigma_s + 1e-3);
}

}  // namespace
}  // namespace driftlab
