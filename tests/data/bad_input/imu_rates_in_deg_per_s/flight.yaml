name: x8_deg_per_s
imu: {file: imu.csv, format: inertialnav_x8, axes: frd}
gnss: {file: ../../../../datasets/inertialnav-x8-testlog2/gps.csv, format: inertialnav_x8, sigma_v_mps: 0.3}
initial: {t_s: 255.0, lat_deg: -37.95968802, lon_deg: 144.7647191, h_m: 18.306,
          v_enu_mps: [-0.456, -0.118, -0.126], roll_deg: -5.67, pitch_deg: 4.71, heading_deg: 192.24}
