// libFuzzer target: every CSV reader on arbitrary bytes must either read them or throw
// InputError; never crash, hang or read out of bounds.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "driftlab/core/input_error.h"
#include "driftlab/io/gnss_reader.h"
#include "driftlab/io/imu_reader.h"
#include "driftlab/io/nav_io.h"
#include "driftlab/io/onboard_reader.h"

namespace {

const std::string& Path() {
  static const std::string p = "/tmp/driftlab_fuzz_csv_" + std::to_string(::getpid()) + ".csv";
  return p;
}

template <typename F>
void Try(F f) {
  try {
    f();
  } catch (const driftlab::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(Path().c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  using namespace driftlab::io;
  for (const char* fmt : {"increments", "inertialnav_x8", "umn_thor"}) {
    ImuReadOptions o;
    o.format = fmt;
    Try([&] { ReadImu(Path(), o); });
    o.allow_gaps = true;
    Try([&] { ReadImu(Path(), o); });
  }
  for (const char* fmt : {"canonical", "inertialnav_x8", "umn_thor"}) {
    GnssReadOptions o;
    o.format = fmt;
    Try([&] { ReadGnss(Path(), o); });
  }
  Try([&] { ReadNav(Path()); });
  Try([&] { ReadOnboardGyroBias(Path(), "umn_thor_nav"); });
  return 0;
}
