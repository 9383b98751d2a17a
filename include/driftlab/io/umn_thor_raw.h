// The UMN Thor log's IMU columns are bias-compensated: from the moment its onboard EKF starts,
// the flight code subtracted the EKF's gyro and accelerometer bias estimates (nav.csv) from the
// sensors before logging them. The raw sensors are quantised (0.05 deg/s, 0.03268 m/s^2): the
// logged value plus the EKF bias lands on that grid in 99.8-100 % of frames, the logged value
// alone in 0.1-3 % (docs/datasets.md). This restores the raw sensors by adding the biases back.
#pragma once

#include <string>

#include "driftlab/core/rotation.h"
#include "driftlab/io/imu_reader.h"

namespace driftlab::io {

/// What the restoration did, and the evidence that the log needed it.
struct RawRestoreReport {
  long frames = 0;                     ///< IMU frames with a running EKF (bias added back)
  double ekf_start_s = 0.0;            ///< the first such frame
  double gyro_on_grid_logged = 0.0;    ///< fraction of those frames whose logged gyros are on
  double gyro_on_grid_restored = 0.0;  ///< the 0.05 deg/s grid, and of the restored gyros
  double accel_on_grid_logged = 0.0;   ///< the same for the accelerometers (0.03268 m/s^2)
  double accel_on_grid_restored = 0.0;
};

/// The raw sensors' quanta of the Thor IMU.
inline constexpr double kThorGyroQuantumRadps = 0.05 * 3.14159265358979323846 / 180.0;
inline constexpr double kThorAccelQuantumMps2 = 0.03268;

/// Add the onboard EKF's biases (nav.csv: p/q/r_bias_radps, ax/ay/az_bias_mps2, FRD, on the same
/// 50 Hz frames as imu.csv) back to the increments of `log`, read from `imu_path` with the
/// rotation `C_b_s` (file axes to body RFU). Every nav.csv frame with a running EKF must be a
/// frame of imu.csv: a log whose frames differ is refused (InputError naming the row).
RawRestoreReport RestoreThorRawSensors(const std::string& imu_path, const std::string& nav_path,
                                       const Mat3& C_b_s, ImuLog* log);

}  // namespace driftlab::io
