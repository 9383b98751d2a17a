# ArduPlane Skywalker X-8, TestLog2 (Nov 2013): 50 Hz MEMS IMU rates (FRD), 5 Hz GPS speed,
# course and down velocity; about 5 minutes airborne with loops and axial rolls. No truth.
# The flight starts at 30 s, on the ground, and ends at 626 s, after landing: it holds the
# stationary minutes before launch (a warm-up drift: the gyros move by hundreds of deg/h) and
# after landing (the settled value), which the static method and the zero-velocity updates use.
# Initial state at 30 s: position and velocity interpolated from the GPS, attitude from the
# onboard AHRS (att.csv) at that sample.
name: inertialnav_x8_testlog2
imu: {file: ../datasets/inertialnav-x8-testlog2/imu.csv, format: inertialnav_x8, axes: frd,
      grade: mems}   # MEMS-class unit (docs/flight_model.md): priors for every method
gnss: {file: ../datasets/inertialnav-x8-testlog2/gps.csv, format: inertialnav_x8, latency_s: auto, sigma_v_mps: 0.3}   # about 0.26 s (summary.json gnss)
initial: {t_s: 30.0, lat_deg: -37.95968870, lon_deg: 144.76481090, h_m: 16.366,
          v_enu_mps: [-0.021, 0.007, -0.136],
          roll_deg: 0.62, pitch_deg: 4.48, heading_deg: 199.07,
          # attitude from the onboard filter on the ground: a few degrees of tilt and heading
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 626.0
# MEMS-class unit: drifts of thousands of deg/h and a noisy gyro; the closed-loop filter
# (the default mode) with wide priors.
kalman: {drift_sigma_deg_per_h: 3000, arw_deg_per_sqrt_h: 1.0, vrw_mps_per_sqrt_h: 1.0}
# The smoother starts from the flight model (grade: mems and the initial sigmas above).
