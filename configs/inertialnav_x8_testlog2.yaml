# ArduPlane Skywalker X-8, TestLog2 (Nov 2013): 50 Hz MEMS IMU rates (FRD), 5 Hz GPS speed,
# course and down velocity; about 5 minutes airborne with loops and axial rolls. No truth.
# Initial state at 255 s (on the ground before launch): position and velocity interpolated
# from the GPS, attitude from the onboard AHRS (att.csv) at that sample.
name: inertialnav_x8_testlog2
imu: {file: ../datasets/inertialnav-x8-testlog2/imu.csv, format: inertialnav_x8, axes: frd,
      grade: mems}   # MEMS-class unit (docs/flight_model.md): priors for every method
gnss: {file: ../datasets/inertialnav-x8-testlog2/gps.csv, format: inertialnav_x8, latency_s: 0.0, sigma_v_mps: 0.3}
initial: {t_s: 255.0, lat_deg: -37.95968802, lon_deg: 144.7647191, h_m: 18.306,
          v_enu_mps: [-0.456, -0.118, -0.126],
          roll_deg: -5.67, pitch_deg: 4.71, heading_deg: 192.24,
          # attitude from the onboard filter on the ground: a few degrees of tilt and heading
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 580.0
# MEMS-class unit: drifts of thousands of deg/h and a noisy gyro; the closed-loop filter
# (the default mode) with wide priors.
kalman: {drift_sigma_deg_per_h: 3000, arw_deg_per_sqrt_h: 1.0, vrw_mps_per_sqrt_h: 1.0}
# The smoother starts from the flight model (grade: mems and the initial sigmas above).
