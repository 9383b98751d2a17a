#include "driftlab/io/drift_io.h"

#include <cmath>
#include <cstdio>

#include "driftlab/core/units.h"
#include "driftlab/io/text_writer.h"

namespace driftlab::io {
namespace {
int Field(char* buf, int cap, double radps) {
  if (!std::isfinite(radps)) return std::snprintf(buf, cap, ",");
  return std::snprintf(buf, cap, ",%.6f", radps * units::kRadPerSecToDegPerHour);
}
}  // namespace

void WriteDriftHistory(const std::string& path, const std::vector<DriftHistorySample>& history) {
  TextWriter w(path);
  w.Line(kDriftHeader);
  char buf[256];
  for (const DriftHistorySample& s : history) {
    int n = std::snprintf(buf, sizeof buf, "%.6f", NsToSeconds(s.t_ns));
    for (int i = 0; i < 3; ++i) n += Field(buf + n, sizeof buf - n, s.drift_b(i));
    for (int i = 0; i < 3; ++i) n += Field(buf + n, sizeof buf - n, s.sigma_b(i));
    w.Raw(buf, n);
  }
  w.Close();
}

}  // namespace driftlab::io
