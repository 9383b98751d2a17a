#include "driftlab/io/velocity_error_io.h"

#include "driftlab/io/text_writer.h"

namespace driftlab::io {

void WriteVelocityError(const std::string& path, const std::vector<VelocityErrorSample>& dv) {
  TextWriter w(path);
  w.Line(kVelocityErrorHeader);
  for (const auto& d : dv) w.Printf("%.6f,%.6f,%.6f", NsToSeconds(d.t_ns), d.dv_e_mps, d.dv_n_mps);
  w.Close();
}

}  // namespace driftlab::io
