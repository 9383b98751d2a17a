# ArduPlane Skywalker X-8, TestLog2: the IMU read from the original MATLAB log (imu.format: mat)
# instead of the CSV extract; otherwise inertialnav_x8_testlog2.yaml. The .mat file is not in the
# repository: it is the original under /work/shared/datasets/inertialnav-x8-testlog2/
# (datasets/inertialnav-x8-testlog2/README.md says where it comes from). The log has one matrix
# per DataFlash message with a *_label list of its columns; times are in milliseconds. Its GPS
# matrix holds speed and course, not the velocity components, so the GNSS is the CSV extract's.
name: inertialnav_x8_testlog2_mat
imu:
  file: /work/shared/datasets/inertialnav-x8-testlog2/TestLog2.mat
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
initial: {t_s: 255.0, lat_deg: -37.95968802, lon_deg: 144.7647191, h_m: 18.306,
          v_enu_mps: [-0.456, -0.118, -0.126],
          roll_deg: -5.67, pitch_deg: 4.71, heading_deg: 192.24,
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 580.0
kalman: {drift_sigma_deg_per_h: 3000, arw_deg_per_sqrt_h: 1.0, vrw_mps_per_sqrt_h: 1.0}
