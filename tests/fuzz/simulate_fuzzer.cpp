// libFuzzer target: a scenario the loader accepts must simulate without a crash, a hang or an
// exception other than InputError (issue 11: a period that rounded to 0 ns gave SIGFPE). Long
// scenarios are loaded only, so that one input stays cheap.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "driftlab/core/input_error.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/sim/scenario.h"
#include "driftlab/sim/simulator.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/driftlab_fuzz_scenario_" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  driftlab::sim::Scenario sc;
  try {
    sc = driftlab::io::LoadScenario(path);
  } catch (const driftlab::InputError&) {
    return 0;
  }
  // Accepted: it must simulate. Anything but InputError is a check the loader is missing.
  if (sc.profile.DurationS() * sc.imu.rate_hz > 20000.0) return 0;
  try {
    const driftlab::sim::SimOutput out = driftlab::sim::Simulate(sc, {});
    if (out.imu.empty() || out.truth.empty()) std::abort();
  } catch (const driftlab::InputError&) {
  }
  return 0;
}
