#include "driftlab/io/velocity_error_io.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "driftlab/io/text_writer.h"

namespace driftlab::io {

void WriteVelocityError(const std::string& path, const std::vector<VelocityErrorSample>& dv) {
  TextWriter w(path);
  w.Line(kVelocityErrorHeader);
  for (const auto& d : dv) {
    if (!(std::isfinite(d.dv_e_mps) && std::isfinite(d.dv_n_mps)))
      throw std::runtime_error(path + ": the velocity error is not finite at t = " +
                               std::to_string(NsToSeconds(d.t_ns)) +
                               " s (the run diverged); nothing was written");
    w.Printf("%.6f,%.6f,%.6f", NsToSeconds(d.t_ns), d.dv_e_mps, d.dv_n_mps);
  }
  w.Close();
}

}  // namespace driftlab::io
