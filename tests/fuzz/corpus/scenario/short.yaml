name: fuzz
seed: 3
truth_rate_hz: 10
start: {lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0, speed_mps: 50.0, heading_deg: 0.0}
imu: {rate_hz: 50, gyro_drift_deg_per_h: [2.0, -1.5, 1.0], arw_deg_per_sqrt_h: 0.005}
gnss: {rate_hz: 5, sigma_v_mps: 0.05, outages: [{start_s: 10, duration_s: 5}], outlier_fraction: 0.1}
segments:
  - {type: straight, duration_s: 20}
  - {type: turn, angle_deg: 90, rate_deg_s: 9}
  - {type: climb, height_m: 30, rate_mps: 5}
  - {type: speed, to_mps: 40, accel_mps2: 2}
