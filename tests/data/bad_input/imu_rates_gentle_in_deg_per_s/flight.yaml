# Written by driftlab simulate. Paths are relative to this file.
name: tiny
imu: {file: imu.csv, format: rates, axes: rfu}
gnss: {file: ../good/gnss.csv, latency_s: 0.000000, sigma_v_mps: 0.050000}
truth: {file: ../good/truth.csv, drift_deg_per_h: [2, -1.5, 1]}
initial: {t_s: 0.000000000, lat_deg: 55.750000000000, lon_deg: 37.620000000000, h_m: 600.000000,
          v_enu_mps: [0.000000000, 50.000000000, 0.000000000],
          roll_deg: -0.0000000000, pitch_deg: 0.0000000000, heading_deg: 0.0000000000}
