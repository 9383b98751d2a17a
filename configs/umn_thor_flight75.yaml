# UMN Thor flight 75 (10 Oct 2012): 50 Hz MEMS IMU (FRD), 1 Hz GPS NED velocity; airborne
# about 211-578 s. No independent truth: the figure of merit is how much each correction
# reduces the free-inertial velocity error. The onboard 15-state EKF's gyro biases are shown
# beside the estimates as an independent reference (not truth). The logged imu.csv columns have
# those EKF biases subtracted from 24.8 s on; the umn_thor reader adds them back (imu.restore_raw,
# the default for this format), so every method sees the raw sensors: their forward gyro (p, body
# y in RFU) reads about -4140 deg/h of bias on the ground before take-off and after landing
# (datasets/umn-thor-flight75/README.md, "Correction").
# The flight starts at 30 s, on the ground, and ends at 696 s, after landing: it holds the
# stationary minutes before take-off and after landing (about 180 s, the static method and the
# zero-velocity updates; stationary: section for the thresholds) and two taxi runs. Initial
# state at 30 s: position and velocity interpolated from the GPS, attitude from the onboard EKF
# (nav.csv) at that frame.
name: umn_thor_flight75
# MEMS-class unit (docs/flight_model.md): drifts of thousands of deg/h and a noisy gyro, declared
# once here for every method (a value in a method's section would hold for that method only).
imu: {file: ../datasets/umn-thor-flight75/imu.csv, format: umn_thor, axes: frd, grade: mems,
      drift_sigma_deg_per_h: 3000, arw_deg_per_sqrt_h: 1.0, vrw_mps_per_sqrt_h: 1.0}
gnss: {file: ../datasets/umn-thor-flight75/gps.csv, format: umn_thor, latency_s: 0.0, sigma_v_mps: 0.3}
onboard_gyro_bias: {file: ../datasets/umn-thor-flight75/nav.csv, format: umn_thor_nav}
initial: {t_s: 30.0, lat_deg: 45.3288373702, lon_deg: -93.2309521584, h_m: 249.415,
          v_enu_mps: [-0.059, 0.196, 0.004],
          roll_deg: 2.449, pitch_deg: 10.754, heading_deg: 83.462,
          # attitude from the onboard filter on the ground: a few degrees of tilt and heading
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 696.0
# The Kalman filter (closed loop, the default mode) and the smoother start from that flight model.
