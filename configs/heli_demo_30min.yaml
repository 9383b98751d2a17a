# The bundled demo flight (what `make demo` runs): simulated helicopter cruise, 30 min, with
# known drifts. Regenerate with: driftlab simulate configs/scenarios/heli_demo_30min.yaml --out DIR
name: heli_demo_30min
imu: {file: ../datasets/heli-demo-30min/imu.csv, format: increments, axes: rfu,
      arw_deg_per_sqrt_h: 0.005, vrw_mps_per_sqrt_h: 0.01}   # the simulated unit's noise
gnss: {file: ../datasets/heli-demo-30min/gnss.csv, latency_s: 0.0, sigma_v_mps: 0.05}
truth: {file: ../datasets/heli-demo-30min/truth.csv, drift_deg_per_h: [2.0, -1.5, 1.0]}
initial: {t_s: 0.0, lat_deg: 55.75, lon_deg: 37.62, h_m: 600.0,
          v_enu_mps: [0.0, 50.0, 0.0], roll_deg: 0.0, pitch_deg: 0.0, heading_deg: 0.0,
          attitude_sigma_deg: 0.1, heading_sigma_deg: 0.5, velocity_sigma_mps: 0.1}
