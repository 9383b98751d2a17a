# ArduPlane Skywalker X-8, TestLog2: the IMU read from the original MATLAB log (imu.format: mat)
# instead of the CSV extract; otherwise inertialnav_x8_testlog2.yaml. The .mat file is not in the
# repository: it is the original under ../../shared/datasets/inertialnav-x8-testlog2/
# (datasets/inertialnav-x8-testlog2/README.md says where it comes from). The log has one matrix
# per DataFlash message with a *_label list of its columns; times are in milliseconds. Its GPS
# matrix holds speed and course, not the velocity components, so the GNSS is the CSV extract's.
name: inertialnav_x8_testlog2_mat
imu:
  file: ../../shared/datasets/inertialnav-x8-testlog2/TestLog2.mat
  format: mat
  mat:
    variable: IMU
    labels: IMU_label
    layout: inertialnav_x8
    columns: {t_boot_s: TimeMS, gyr_x_radps: GyrX, gyr_y_radps: GyrY, gyr_z_radps: GyrZ,
              acc_x_mps2: AccX, acc_y_mps2: AccY, acc_z_mps2: AccZ}
    scale: {t_boot_s: 0.001}
  axes: frd
  grade: mems
gnss: {file: ../datasets/inertialnav-x8-testlog2/gps.csv, format: inertialnav_x8, latency_s: 0.0, sigma_v_mps: 0.3}
initial: {t_s: 30.0, lat_deg: -37.95968870, lon_deg: 144.76481090, h_m: 16.366,
          v_enu_mps: [-0.021, 0.007, -0.136],
          roll_deg: 0.62, pitch_deg: 4.48, heading_deg: 199.07,
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 626.0
kalman: {feedback_heading_sigma_deg: 180, feedback_drift_sigma_deg_per_h: 100000, drift_sigma_deg_per_h: 3000, arw_deg_per_sqrt_h: 1.0, vrw_mps_per_sqrt_h: 1.0}
