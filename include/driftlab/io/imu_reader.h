// IMU log readers. Canonical imu.csv (increments, or the rates variant detected by its header)
// and the bundled datasets' formats; all end as ImuSample increments in body RFU.
#pragma once

#include <string>
#include <vector>

#include "driftlab/core/nav_state.h"
#include "driftlab/core/rotation.h"
#include "driftlab/io/mat_columns.h"

namespace driftlab::io {

struct ImuReadOptions {
  /// increments | rates (canonical; either is detected by its header) | inertialnav_x8 | umn_thor
  /// | mat (a MATLAB log: `mat` says where the columns of one of the other layouts are)
  std::string format = "increments";
  MatColumns mat;  ///< format mat only
  /// rfu | frd: the axes of the file's columns. Empty: the format's own (rfu for canonical).
  std::string axes;
  /// Rotation from the file's (sensor) axes to body RFU applied after `axes` (identity default).
  Mat3 C_b_s = Mat3::Identity();
  double max_gap_s = 1.0;   ///< a longer step between samples is an error...
  bool allow_gaps = false;  ///< ...unless allowed: then it is recorded in ImuLog::gaps
};

inline const char* kImuIncrementsHeader =
    "t_s,dtheta_x_rad,dtheta_y_rad,dtheta_z_rad,dvel_x_mps,dvel_y_mps,dvel_z_mps";
inline const char* kImuRatesHeader = "t_s,w_x_radps,w_y_radps,w_z_radps,f_x_mps2,f_y_mps2,f_z_mps2";

/// Rotation taking vectors in the named axes to body RFU.
Mat3 AxesToRfu(const std::string& axes);

struct ImuLog {
  TimeNs t_start_ns = 0;  ///< the first row's time
  /// The first row's values (increments, or rates for the rates format) in body RFU: used when
  /// the initial state is before the log (the row is then the increment from initial.t_s on).
  Vec3 first_a = Vec3::Zero(), first_b = Vec3::Zero();
  bool rates = false;
  std::vector<ImuSample> samples;  ///< increments over (previous t, t], from the second row on
  struct Gap {
    TimeNs from_ns, to_ns;
    long line;  ///< the row after the gap
  };
  std::vector<Gap> gaps;  ///< longer than max_gap_s (only with allow_gaps); no sample spans one
};

/// Read and validate. Throws InputError "file:line: ..." on the first bad row.
ImuLog ReadImu(const std::string& path, const ImuReadOptions& options);

/// Write canonical increments (the exact header above).
void WriteImuIncrements(const std::string& path, const std::vector<ImuSample>& imu);

}  // namespace driftlab::io
