#include "driftlab/estimators/static_estimator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "driftlab/core/earth.h"
#include "driftlab/core/format.h"
#include "driftlab/core/units.h"
#include "driftlab/estimators/random_effects.h"
#include "driftlab/ins/stationary_detector.h"

namespace driftlab {
namespace {

constexpr double kBlockS = 1.0;
Vec3 DegH(const Vec3& v) { return v * units::kRadPerSecToDegPerHour; }

}  // namespace

StaticSegmentEstimate EstimateStaticSegment(const Flight& flight, TimeNs from_ns, TimeNs to_ns) {
  StaticSegmentEstimate out;
  out.from_ns = from_ns;
  out.to_ns = to_ns;
  Vec3 sum_dtheta = Vec3::Zero(), sum_dvel = Vec3::Zero();
  double T = 0.0;
  std::vector<Vec3> block_means;
  Vec3 block_dtheta = Vec3::Zero();
  double block_t = 0.0;
  TimeNs prev = flight.initial.t_ns;
  for (const ImuSample& s : flight.imu) {
    const TimeNs p = prev;
    prev = s.t_ns;
    if (p < from_ns || s.t_ns > to_ns) continue;
    const double dt = DtSeconds(p, s.t_ns);
    sum_dtheta += s.dtheta_b;
    sum_dvel += s.dvel_b;
    T += dt;
    block_dtheta += s.dtheta_b;
    block_t += dt;
    if (block_t >= kBlockS - 1e-9) {
      block_means.push_back(block_dtheta / block_t);
      block_dtheta.setZero();
      block_t = 0.0;
    }
  }
  if (T <= 0.0) {
    out.drift_b = out.sigma_b = Vec3::Constant(kNaN);
    return out;
  }
  const Vec3 w_mean_b = sum_dtheta / T;
  const Vec3 f_mean_b = sum_dvel / T;
  // Batch means: the spread of the 1-s block means.
  Vec3 var_mean = Vec3::Zero();
  const int nb = static_cast<int>(block_means.size());
  if (nb >= 2) {
    Vec3 m = Vec3::Zero();
    for (const Vec3& b : block_means) m += b;
    m /= nb;
    for (const Vec3& b : block_means) var_mean += (b - m).cwiseProduct(b - m);
    var_mean /= static_cast<double>(nb - 1) * nb;
  }
  const double arw = flight.model.arw_deg_per_sqrt_h * units::kDegPerSqrtHourToRadPerSqrtSec;
  const double var_floor = arw * arw / T;
  var_mean = var_mean.cwiseMax(var_floor);

  // The Earth rate in body axes.
  const double lat = flight.initial.lat_rad;
  const Vec3 w_ie_n = earth::EarthRateN(lat);
  const Vec3 up_b = f_mean_b.normalized();
  Vec3 w_ie_b, var_earth = Vec3::Zero();
  const double heading_sigma_rad = units::DegToRad(flight.model.heading_sigma_deg);
  if (from_ns == flight.initial.t_ns && heading_sigma_rad < units::DegToRad(30.0)) {
    // The initial attitude holds through the segment: the whole Earth rate is known but for the
    // heading's uncertainty, which turns the horizontal part about the vertical.
    const Mat3 C_n_b = flight.initial.C_n_b();
    w_ie_b = C_n_b.transpose() * w_ie_n;
    const Vec3 dw_b = C_n_b.transpose() * (Vec3::UnitZ().cross(w_ie_n)) * heading_sigma_rad;
    var_earth = dw_b.cwiseProduct(dw_b);
    out.heading_known = true;
  } else {
    w_ie_b = earth::kOmegaIe * std::sin(lat) * up_b;
    const double h = earth::kOmegaIe * std::cos(lat);
    const Mat3 horizontal = Mat3::Identity() - up_b * up_b.transpose();
    var_earth = 0.5 * h * h * horizontal.diagonal();
  }
  out.drift_b = w_mean_b - w_ie_b;
  out.sigma_b = (var_mean + var_earth).cwiseSqrt();
  return out;
}

std::vector<StaticSegmentEstimate> EstimateStaticSegments(const Flight& flight) {
  std::vector<StaticSegmentEstimate> out;
  for (const StationarySegment& s : DetectStationarySegments(flight))
    out.push_back(EstimateStaticSegment(flight, s.from_ns, s.to_ns));
  return out;
}

double SigmaAlong(const StaticSegmentEstimate& segment, const Vec3& u_b) {
  return std::sqrt(u_b.dot(segment.sigma_b.cwiseProduct(segment.sigma_b).asDiagonal() * u_b));
}

DriftEstimate StaticEstimator::Run(const Flight& flight) {
  const auto wall0 = std::chrono::steady_clock::now();
  DriftEstimate e;
  e.method = name();
  EstimatorDiagnostics& dg = e.diagnostics;
  std::vector<StaticSegmentEstimate> est;
  for (const StaticSegmentEstimate& se : EstimateStaticSegments(flight))
    if (se.drift_b.allFinite() && se.sigma_b.allFinite()) est.push_back(se);
  double total_s = 0.0;
  for (const StaticSegmentEstimate& s : est) total_s += DtSeconds(s.from_ns, s.to_ns);
  dg.figures = {{"segments", static_cast<double>(est.size())}, {"stationary_s", total_s}};
  if (est.empty()) {
    dg.notes.push_back("no stationary segment in the flight (stationary: GNSS speed under " +
                       Format("%.2g m/s and the IMU quiet for %.0f s",
                              flight.stationary.gnss_speed_max_mps,
                              flight.stationary.min_duration_s) +
                       "): no estimate");
    e.summary = "static: no stationary segment, no estimate";
    e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return e;
  }
  // Inverse-variance combination, and the history as it grows segment by segment.
  Vec3 wsum = Vec3::Zero(), wx = Vec3::Zero();
  for (size_t k = 0; k < est.size(); ++k) {
    const Vec3 w = est[k].sigma_b.cwiseProduct(est[k].sigma_b).cwiseInverse();
    wsum += w;
    wx += w.cwiseProduct(est[k].drift_b);
    DriftHistorySample h;
    h.t_ns = est[k].to_ns;
    h.drift_b = wx.cwiseQuotient(wsum);
    h.sigma_b = wsum.cwiseInverse().cwiseSqrt();
    e.history.push_back(h);
    const double from = NsToSeconds(est[k].from_ns), to = NsToSeconds(est[k].to_ns);
    const Vec3 d = DegH(est[k].drift_b), sg = DegH(est[k].sigma_b);
    dg.notes.push_back(
        Format("stationary %.1f-%.1f s (%.0f s, heading %s): drift %.1f / %.1f / "
               "%.1f +/- %.1f / %.1f / %.1f deg/h",
               from, to, to - from, est[k].heading_known ? "known" : "unknown", d.x(), d.y(), d.z(),
               sg.x(), sg.y(), sg.z()));
    const std::string p = "segment_" + std::to_string(k + 1) + "_";
    dg.figures.push_back({p + "from_s", from});
    dg.figures.push_back({p + "to_s", to});
    for (int i = 0; i < 3; ++i) {
      dg.figures.push_back({p + "drift_" + "xyz"[i] + "_deg_per_h", d(i)});
      dg.figures.push_back({p + "sigma_" + "xyz"[i] + "_deg_per_h", sg(i)});
    }
  }
  e.drift_b = wx.cwiseQuotient(wsum);
  e.sigma_b = wsum.cwiseInverse().cwiseSqrt();
  int inconsistent = 0;
  if (est.size() >= 2) {
    // Segments that disagree beyond their sigmas: the drift differs between them by more than
    // the noise (warm-up, turn-on, vibration); the random-effects sigma carries the scatter.
    for (int i = 0; i < 3; ++i) {
      std::vector<double> value, sigma;
      for (const StaticSegmentEstimate& s : est) {
        value.push_back(s.drift_b(i));
        sigma.push_back(s.sigma_b(i));
      }
      const RandomEffects r = CombineRandomEffects(value, sigma);
      const double chi2 = r.chi2, tau2 = r.tau2;
      const int dof = r.dof;
      dg.figures.push_back({std::string("chi2_") + "xyz"[i], chi2});
      if (!r.inconsistent) continue;
      e.drift_b(i) = r.mean;
      e.sigma_b(i) = r.sigma;
      ++inconsistent;
      const StaticSegmentEstimate &a = est.front(), &b = est.back();
      dg.notes.push_back(Format(
          "warning: axis %c: the stationary segments disagree (chi-square %.1f with %d dof): "
          "%.1f +/- %.1f deg/h at %.0f s against %.1f +/- %.1f deg/h at %.0f s: warm-up or "
          "turn-on drift, the drift is not constant; combined with a between-segment "
          "scatter of %.1f deg/h",
          "xyz"[i], chi2, dof, DegH(a.drift_b)(i), DegH(a.sigma_b)(i), NsToSeconds(a.from_ns),
          DegH(b.drift_b)(i), DegH(b.sigma_b)(i), NsToSeconds(b.from_ns),
          std::sqrt(tau2) * units::kRadPerSecToDegPerHour));
    }
  }
  if (!e.history.empty()) {
    e.history.back().drift_b = e.drift_b;
    e.history.back().sigma_b = e.sigma_b;
  }
  dg.figures.push_back({"inconsistent_axes", static_cast<double>(inconsistent)});
  const Vec3 d = DegH(e.drift_b), sg = DegH(e.sigma_b);
  e.summary = Format("static: %zu stationary segments, %.0f s\n", est.size(), total_s) +
              Format("drift x %.2f +/- %.2f deg/h, y %.2f +/- %.2f deg/h, z %.2f +/- %.2f deg/h",
                     d.x(), sg.x(), d.y(), sg.y(), d.z(), sg.z());
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return e;
}

}  // namespace driftlab
