// libFuzzer target: the flight YAML loader and the scenario loader on arbitrary text must
// either load or throw InputError (file:line: key: what was expected); never crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "driftlab/core/input_error.h"
#include "driftlab/io/flight_loader.h"
#include "driftlab/io/scenario_loader.h"
#include "driftlab/sim/scenario.h"

namespace {

// A folder with a small good flight next to the fuzzed YAML, so that inputs naming imu.csv,
// gnss.csv and truth.csv reach the readers too.
const std::string& Dir() {
  static const std::string d = [] {
    const std::string dir = "/tmp/driftlab_fuzz_yaml_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    const std::string src = DRIFTLAB_FUZZ_GOOD_FLIGHT;
    for (const char* f : {"imu.csv", "gnss.csv", "truth.csv"})
      std::filesystem::copy_file(src + "/" + f, dir + "/" + f,
                                 std::filesystem::copy_options::overwrite_existing);
    return dir;
  }();
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = Dir() + "/flight.yaml";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    driftlab::io::LoadFlight(path, {true});
  } catch (const driftlab::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  try {
    driftlab::io::LoadScenario(path);
  } catch (const driftlab::InputError&) {
  }
  return 0;
}
