# The bundled demo flight (datasets/heli-demo-30min): the helicopter cruise of
# heli_moscow_60min, shortened to 30 minutes and logged at 50 Hz to keep the files small.
name: heli_demo_30min
seed: 7
truth_rate_hz: 10
start: {lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0, speed_mps: 50.0, heading_deg: 0.0}
imu:
  rate_hz: 50
  gyro_drift_deg_per_h: [2.0, -1.5, 1.0]
  arw_deg_per_sqrt_h: 0.005
  vrw_mps_per_sqrt_h: 0.01
gnss:
  rate_hz: 10
  sigma_v_mps: 0.05
  sigma_pos_m: 1.0
  latency_s: 0.0
segments:
  - {type: straight, duration_s: 240}
  - {type: turn, angle_deg: 90, rate_deg_s: 3}
  - {type: straight, duration_s: 240}
  - {type: turn, angle_deg: -180, rate_deg_s: 3}
  - {type: straight, duration_s: 200}
  - {type: climb, height_m: 300, rate_mps: 5}
  - {type: straight, duration_s: 240}
  - {type: turn, angle_deg: 180, rate_deg_s: 3}
  - {type: straight, duration_s: 200}
  - {type: turn, angle_deg: -90, rate_deg_s: 3}
  - {type: straight, duration_s: 415}
