#!/usr/bin/env python3
"""Figures and report.html of a `driftlab compare` folder.

Usage: report.py DIR

Reads DIR/summary.json, DIR/drift_<method>.csv, DIR/velocity_error.csv (and
DIR/onboard_gyro_bias.csv when present) and writes, like the paper's figures:
  drift_<method>.png     drift history per axis with its 1-sigma band and the truth (figs. 1, 3)
  velocity_<method>.png  East and North velocity error before/after the correction (figs. 2, 4)
  heldout.png            held-out GNSS validation: the prediction error over each withheld coast
  report.html            the table, the verdicts, the held-out score and every figure on one page
"""
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MAX_POINTS = 4000


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().lstrip("# ").split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, missing_values="", filling_values=np.nan)
    data = np.atleast_2d(data)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def decimate(*cols):
    n = len(cols[0])
    step = max(1, n // MAX_POINTS)
    return [c[::step] for c in cols]


def fmt(v, f="%.4f"):
    return "&ndash;" if v is None else f % v


def drift_figure(out_dir, method, truth, onboard):
    d = read_csv(os.path.join(out_dir, "drift_%s.csv" % method))
    t = d["t_s"] / 60.0
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for i, (ax, axis) in enumerate(zip(axes, "xyz")):
        v, s = d["drift_%s_deg_per_h" % axis], d["sigma_%s_deg_per_h" % axis]
        tt, vv, ss = decimate(t, v, s)
        ax.plot(tt, vv, color="tab:red" if axis == "x" else ("tab:blue" if axis == "y" else "tab:green"),
                lw=1.2, label="estimate")
        if np.isfinite(ss).any():
            ax.fill_between(tt, vv - ss, vv + ss, color="0.6", alpha=0.35, lw=0, label="1-sigma")
        if truth is not None and truth[i] is not None:
            ax.axhline(truth[i], color="k", ls="--", lw=1, label="truth")
        if onboard is not None:
            ot, ov = decimate(onboard["t_s"] / 60.0, onboard["bias_%s_deg_per_h" % axis])
            ax.plot(ot, ov, color="tab:purple", lw=1, ls=":", label="onboard EKF")
        if not np.isfinite(v).any():
            ax.text(0.5, 0.5, "not estimated by this method", transform=ax.transAxes, ha="center")
        ax.set_ylabel("w_%s [deg/h]" % axis)
        ax.grid(alpha=0.3)
        finite = vv[np.isfinite(vv)]
        if finite.size > 10:  # keep the early transient from hiding the converged part
            lo, hi = np.percentile(finite, [2, 98])
            pad = max(0.2 * (hi - lo), 0.05)
            if truth is not None and truth[i] is not None:
                lo, hi = min(lo, truth[i]), max(hi, truth[i])
            ax.set_ylim(lo - pad, hi + pad)
    axes[0].legend(loc="upper right", fontsize=8, ncol=4)
    axes[-1].set_xlabel("time [min]")
    fig.suptitle("Gyro drift estimate, body axes: %s" % method)
    fig.tight_layout()
    name = "drift_%s.png" % method
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    plt.close(fig)
    return name


def velocity_figure(out_dir, method, ve):
    t = ve["t_s"] / 60.0
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for ax, comp, label in zip(axes, "en", ("East", "North")):
        tt, b, a = decimate(t, ve["dv_%s_before_mps" % comp], ve["dv_%s_after_%s_mps" % (comp, method)])
        ax.plot(tt, b, color="tab:red", lw=1, label="before (raw gyros)")
        ax.plot(tt, a, color="tab:blue", lw=1, label="after (%s correction)" % method)
        ax.set_ylabel("dV_%s [m/s]" % label[0])
        ax.set_title("%s velocity error of the free-inertial SINS (INS - GNSS)" % label, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    axes[-1].set_xlabel("time [min]")
    fig.tight_layout()
    name = "velocity_%s.png" % method
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    plt.close(fig)
    return name


def heldout_figure(out_dir, rows):
    """Horizontal prediction error |INS - GNSS| over the withheld coasts, one line per row."""
    h = read_csv(os.path.join(out_dir, "heldout.csv"))
    t = h["t_s"] / 60.0
    fig, ax = plt.subplots(1, 1, figsize=(9, 4))
    for name in rows:
        e, n = h.get("dv_e_%s_mps" % name), h.get("dv_n_%s_mps" % name)
        if e is None or n is None:
            continue
        err = np.hypot(e, n)
        # One line per coast: break the line between blocks.
        block = h["block"]
        err = np.where(np.concatenate(([False], np.diff(block) != 0)), np.nan, err)
        ax.semilogy(t, err, lw=1, label=name)
    ax.set_xlabel("time [min]")
    ax.set_ylabel("|dV| horizontal [m/s]")
    ax.set_title("Held-out GNSS: prediction error over each withheld 30-s coast (re-aligned from training epochs)",
                 fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "heldout.png"), dpi=90)
    plt.close(fig)
    return "heldout.png"


def heldout_html(s, out_dir):
    v = s.get("validation") or {}
    if v.get("method") != "heldout":
        skipped = v.get("skipped")
        return "<p>Held-out GNSS validation skipped: %s</p>" % html.escape(skipped) if skipped else ""
    rows = v["heldout"]
    png = heldout_figure(out_dir, list(rows.keys()))
    trs = []
    for name, r in rows.items():
        p = r["paired_vs_best"]
        judged = "best" if p["best"] == name else (
            "significantly worse (t = %s)" % fmt(p["t"], "%.1f") if p["significantly_worse"]
            else "not significantly worse (t = %s)" % fmt(p["t"], "%.1f"))
        trs.append("<tr><th>%s</th><td>%s</td><td>%s</td><td>%s</td>%s<td style='text-align:left'>%s</td></tr>" % (
            html.escape(name), fmt(r["rms_e_mps"], "%.3f"), fmt(r["rms_n_mps"], "%.3f"), fmt(r["rms_h_mps"], "%.3f"),
            "".join("<td>%s</td>" % fmt(x, "%.3g") for x in r["jackknife_sigma_deg_per_h"]), judged))
    return """<h2>Held-out GNSS validation</h2>
<p>%d blocks of %.0f s after a %.0f-s burn-in, in %d interleaved folds: each method ran on the training epochs of
each fold, and its drift is scored by how well the re-aligned inertial system predicts the withheld GNSS velocity
over each coast (lower is better). The fold spread is the jackknife standard deviation of the drift.</p>
<table><tr><th>row</th><th>RMS E [m/s]</th><th>RMS N [m/s]</th><th>RMS horizontal [m/s]</th>
<th>fold spread x</th><th>y</th><th>z [deg/h]</th><th>against the best</th></tr>%s</table>
<img src="%s" alt="held-out coasts">""" % (v["blocks"], v["block_s"], v["burn_in_s"], v["folds"], "\n".join(trs), png)


def main(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        s = json.load(f)
    truth = s.get("truth_drift_deg_per_h")
    onboard_path = os.path.join(out_dir, "onboard_gyro_bias.csv")
    onboard = read_csv(onboard_path) if os.path.exists(onboard_path) else None
    ve = read_csv(os.path.join(out_dir, "velocity_error.csv"))
    methods = list(s["methods"].keys())
    figures = []
    for m in methods:
        figures.append((m, drift_figure(out_dir, m, truth, onboard), velocity_figure(out_dir, m, ve)))

    before = s["velocity_error"]["before"]
    rows = []
    for m in methods:
        r = s["methods"][m]
        a = s["velocity_error"]["after"][m]
        err = r.get("error_deg_per_h")
        rows.append(
            "<tr><th>%s</th>%s%s%s<td>%s / %s</td><td>%s / %s</td><td>%s</td><td>%.2f</td>"
            "<td style='text-align:left'>%s</td></tr>"
            % (html.escape(m),
               "".join("<td>%s</td>" % fmt(v) for v in r["drift_deg_per_h"]),
               "".join("<td>%s</td>" % fmt(v) for v in r["sigma_deg_per_h"]),
               "".join("<td>%s</td>" % fmt(v) for v in err) if err else "",
               fmt(a["rms_e_mps"], "%.3f"), fmt(a["rms_n_mps"], "%.3f"),
               fmt(before["rms_e_mps"] / a["rms_e_mps"] if a["rms_e_mps"] else None, "%.1fx"),
               fmt(before["rms_n_mps"] / a["rms_n_mps"] if a["rms_n_mps"] else None, "%.1fx"),
               fmt(r.get("transient_s"), "%.0f s"), r.get("wall_s", 0.0),
               "<b>%s</b>%s" % (html.escape(r.get("verdict", "")), "".join(
                   "<br>" + html.escape(w) for w in r.get("verdict_reasons", [])))))
    err_head = "<th colspan=3>error vs truth [deg/h]</th>" if truth else ""
    err_sub = "<th>x</th><th>y</th><th>z</th>" if truth else ""
    notes = []
    for m in methods:
        for n in s["methods"][m].get("notes", []):
            notes.append("<li><b>%s</b>: %s</li>" % (html.escape(m), html.escape(n)))
    onboard_html = ""
    if "onboard_gyro_bias" in s:
        ob = s["onboard_gyro_bias"]
        onboard_html = "<p>Independent reference (not truth): %s at t = %.1f s: [%s] deg/h.</p>" % (
            html.escape(ob["source"]), ob["t_s"], ", ".join(fmt(v, "%.1f") for v in ob["drift_deg_per_h"]))
    truth_html = ""
    if truth:
        truth_html = "<p>Truth (simulation): [%s] deg/h.</p>" % ", ".join(fmt(v, "%.3f") for v in truth)
    figs = "".join(
        '<h2>%s</h2><img src="%s" alt="drift history, %s"><img src="%s" alt="velocity errors, %s">'
        % (html.escape(m), d, html.escape(m), v, html.escape(m)) for m, d, v in figures)
    page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>driftlab: %(flight)s</title>
<style>body{font-family:sans-serif;margin:2em;max-width:1000px}table{border-collapse:collapse}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}img{max-width:100%%;display:block;margin:1em 0}</style>
</head><body>
<h1>Gyro drift estimation: %(flight)s</h1>
<p>Flight of %(duration).0f s. Free-inertial velocity error with raw gyros: RMS East %(be).3f m/s,
North %(bn).3f m/s (max %(me).3f / %(mn).3f m/s). Each method's final estimate is subtracted from the
gyros and the free-inertial SINS re-run.</p>%(truth)s%(onboard)s
<table><tr><th rowspan=2>method</th><th colspan=3>drift [deg/h]</th><th colspan=3>1-sigma [deg/h]</th>%(eh)s
<th rowspan=2>RMS dV E / N after [m/s]</th><th rowspan=2>reduction E / N</th><th rowspan=2>transient</th>
<th rowspan=2>wall [s]</th><th rowspan=2>verdict</th></tr>
<tr><th>x</th><th>y</th><th>z</th><th>x</th><th>y</th><th>z</th>%(es)s</tr>
%(rows)s</table>
%(heldout)s
<ul>%(notes)s</ul>
%(figs)s
</body></html>
""" % dict(flight=html.escape(s["flight"]), duration=s["duration_s"], be=before["rms_e_mps"],
           bn=before["rms_n_mps"], me=before["max_e_mps"], mn=before["max_n_mps"], truth=truth_html,
           onboard=onboard_html, eh=err_head, es=err_sub, rows="\n".join(rows), notes="".join(notes),
           figs=figs, heldout=heldout_html(s, out_dir))
    with open(os.path.join(out_dir, "report.html"), "w") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
