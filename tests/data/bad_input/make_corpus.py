#!/usr/bin/env python3
"""Regenerate the bad-input corpus from good/ (a 60 s simulated flight).

Each case is a folder with a flight.yaml and the one file that is wrong; the good files are
referenced from ../good/. tests/io/bad_input_cli_test.cpp runs `driftlab compare` on every case
and expects exit code 2, the message in EXPECTED (file, line or key, what was expected) and no
output folder. Run from this folder: python3 make_corpus.py
"""
import os
import re

GOOD = open("good/flight.yaml").read()
IMU = open("good/imu.csv").read().splitlines(keepends=True)
GNSS = open("good/gnss.csv").read().splitlines(keepends=True)


def flight(imu="../good/imu.csv", gnss="../good/gnss.csv", extra="", yaml=None):
    y = yaml if yaml is not None else GOOD
    y = y.replace("file: imu.csv", "file: " + imu).replace("file: gnss.csv", "file: " + gnss)
    y = y.replace("file: truth.csv", "file: ../good/truth.csv")
    return y + extra


def field(line, col, value):
    parts = line.rstrip("\n").split(",")
    parts[col] = value
    return ",".join(parts) + "\n"


def x8_in_deg_per_s():
    # 40 s of the real X-8 log (take-off roll and climb-out, rates up to about 45 deg/s) with
    # the gyro columns written in deg/s under the rad/s header.
    src = "../../../datasets/inertialnav-x8-testlog2/imu.csv"
    lines = open(src).read().splitlines(keepends=True)
    out = [lines[0]]
    for line in lines[1:]:
        p = line.rstrip("\n").split(",")
        if 255.0 <= float(p[1]) <= 295.0:
            for c in (2, 3, 4):
                p[c] = "%.5f" % (float(p[c]) * 57.29578)
            out.append(",".join(p) + "\n")
    return "".join(out)


def good_as_rates_in_deg_per_s():
    # The good flight (a gentle 30 deg turn, rates below 1 deg/s) as rates with the gyro
    # columns in deg/s under the rad/s header: below the 40 rad/s magnitude limit, so only the
    # gyro-vs-GNSS-course check can see the unit mistake.
    out = ["t_s,w_x_radps,w_y_radps,w_z_radps,f_x_mps2,f_y_mps2,f_z_mps2\n"]
    t_prev = None
    for line in IMU[1:]:
        p = [float(x) for x in line.split(",")]
        dt = p[0] - t_prev if t_prev is not None else None
        t_prev = p[0]
        if dt is None:
            w, f = [0.0] * 3, [0.0, 0.0, 9.81]
        else:
            w = [x / dt * 57.29578 for x in p[1:4]]
            f = [x / dt for x in p[4:7]]
        out.append("%.6f,%s\n" % (p[0], ",".join("%.9e" % x for x in w + f)))
    return "".join(out)


X8_YAML = """name: x8_deg_per_s
imu: {file: imu.csv, format: inertialnav_x8, axes: frd}
gnss: {file: ../../../../datasets/inertialnav-x8-testlog2/gps.csv, format: inertialnav_x8, sigma_v_mps: 0.3}
initial: {t_s: 255.0, lat_deg: -37.95968802, lon_deg: 144.7647191, h_m: 18.306,
          v_enu_mps: [-0.456, -0.118, -0.126], roll_deg: -5.67, pitch_deg: 4.71, heading_deg: 192.24}
"""


CASES = {
    # name: (files {name: text}, flight.yaml text)
    "imu_empty": ({"imu.csv": ""}, flight(imu="imu.csv")),
    "imu_header_only": ({"imu.csv": IMU[0]}, flight(imu="imu.csv")),
    "imu_wrong_columns": ({"imu.csv": "".join([IMU[0]] + IMU[1:50] + [IMU[50].rstrip("\n") + ",7\n"] + IMU[51:])}, flight(imu="imu.csv")),
    "imu_missing_column": ({"imu.csv": "".join(",".join(l.split(",")[:6]) + "\n" for l in IMU)}, flight(imu="imu.csv")),
    "imu_non_numeric": ({"imu.csv": "".join(IMU[:100] + [field(IMU[100], 3, "1.2.3")] + IMU[101:])}, flight(imu="imu.csv")),
    "imu_nan": ({"imu.csv": "".join(IMU[:200] + [field(IMU[200], 1, "NaN")] + IMU[201:])}, flight(imu="imu.csv")),
    "imu_inf": ({"imu.csv": "".join(IMU[:300] + [field(IMU[300], 5, "inf")] + IMU[301:])}, flight(imu="imu.csv")),
    "imu_truncated_last_line": ({"imu.csv": "".join(IMU[:-1]) + IMU[-1][:25]}, flight(imu="imu.csv")),
    "imu_duplicate_time": ({"imu.csv": "".join(IMU[:400] + [IMU[399]] + IMU[400:])}, flight(imu="imu.csv")),
    "imu_decreasing_time": ({"imu.csv": "".join(IMU[:450] + [IMU[451], IMU[450]] + IMU[452:])}, flight(imu="imu.csv")),
    "imu_gap": ({"imu.csv": "".join(IMU[:250] + IMU[280:])}, flight(imu="imu.csv", extra="")),
    "imu_rates_in_deg_per_s": ({"imu.csv": x8_in_deg_per_s()}, X8_YAML),
    "imu_rates_gentle_in_deg_per_s": ({"imu.csv": good_as_rates_in_deg_per_s()}, flight(imu="imu.csv").replace("format: increments", "format: rates")),
    "gnss_no_overlap": ({"gnss.csv": "".join([GNSS[0]] + [field(l, 0, "%.3f" % (float(l.split(",")[0]) + 1000.0)) for l in GNSS[1:]])}, flight(gnss="gnss.csv")),
    "gnss_nan": ({"gnss.csv": "".join(GNSS[:10] + [field(GNSS[10], 5, "nan")] + GNSS[11:])}, flight(gnss="gnss.csv")),
    "yaml_unknown_key": ({}, flight(extra="gyro_units: degrees\n")),
    "yaml_missing_key": ({}, flight().replace("h_m: 600.000000,", "")),
    "yaml_wrong_type": ({}, flight().replace("latency_s: 0.000000", "latency_s: [0.7]")),
    "yaml_missing_file": ({}, flight(imu="../good/imu_missing.csv")),
}

for name, (files, yaml) in CASES.items():
    os.makedirs(name, exist_ok=True)
    for f, text in files.items():
        with open(os.path.join(name, f), "w") as out:
            out.write(text)
    with open(os.path.join(name, "flight.yaml"), "w") as out:
        out.write(yaml)
print("wrote %d cases" % len(CASES))
