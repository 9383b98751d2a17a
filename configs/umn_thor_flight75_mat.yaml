# UMN Thor flight 75 read from the original MATLAB log (imu.format: mat, gnss.format: mat)
# instead of the CSV extracts: the same flight as umn_thor_flight75.yaml, the same samples
# (tests/io/mat_reader_test.cpp). The .mat file is not in the repository: it is the original
# under ../../shared/datasets/umn-thor-flight75/ (datasets/umn-thor-flight75/README.md says where
# it comes from). Every signal is a field of the struct flight_data, one value per 50 Hz frame;
# the GPS fields are held between fixes, so a GPS row is taken where GPS_TOW changes.
# Its IMU fields are the bias-compensated ones of imu.csv (datasets/umn-thor-flight75/README.md,
# "Correction"); restoring the raw sensors is done for the CSV extract only (imu.format: umn_thor
# with nav.csv), because the .mat's single-precision times do not match the EKF's frames exactly.
# So this flight reads the sensors as logged (imu.restore_raw: false, with a warning): a test of
# the .mat reader, not a flight to estimate the raw drifts from.
name: umn_thor_flight75_mat
imu:
  file: ../../shared/datasets/umn-thor-flight75/thor_flight75_WaypointTracker_150squareWaypointNew_2012_10_10.mat
  format: mat
  mat:
    variable: flight_data
    layout: umn_thor   # the columns of imu.format: umn_thor, found in the struct's fields
    columns: {t_s: time, p_radps: p, q_radps: q, r_radps: r, ax_mps2: ax, ay_mps2: ay,
              az_mps2: az, imu_status: imuStatus}
  axes: frd
  grade: mems   # and the unit's noise and drift prior, declared once for every method
  drift_sigma_deg_per_h: 3000
  arw_deg_per_sqrt_h: 1.0
  vrw_mps_per_sqrt_h: 1.0
  restore_raw: false
gnss:
  file: ../../shared/datasets/umn-thor-flight75/thor_flight75_WaypointTracker_150squareWaypointNew_2012_10_10.mat
  format: mat
  mat:
    variable: flight_data
    layout: umn_thor
    columns: {t_s: time, lat_deg: lat, lon_deg: lon, alt_m: alt, vn_mps: vn, ve_mps: ve,
              vd_mps: vd, sat_visible: satVisible}
    sample_on_change: GPS_TOW
  latency_s: 0.0
  sigma_v_mps: 0.3
onboard_gyro_bias: {file: ../datasets/umn-thor-flight75/nav.csv, format: umn_thor_nav}
initial: {t_s: 30.0, lat_deg: 45.3288373702, lon_deg: -93.2309521584, h_m: 249.415,
          v_enu_mps: [-0.059, 0.196, 0.004],
          roll_deg: 2.449, pitch_deg: 10.754, heading_deg: 83.462,
          attitude_sigma_deg: 3, heading_sigma_deg: 10, velocity_sigma_mps: 1.0}
end_t_s: 696.0
