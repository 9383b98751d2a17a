#include "driftlab/solvers/drift_observability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "driftlab/core/units.h"

namespace driftlab::solvers {

namespace {

constexpr double kSchulerPeriodS = 84.4 * 60.0;
constexpr double kTurnRateDegS = 1.0;          // a turn: |heading rate| above this ...
constexpr double kMinTurnS = 5.0;              // ... for at least this long
constexpr double kAccelThresholdMps2 = 0.3;    // "accelerating" for the excitation figure
constexpr double kNumericalZeroRatio = 1e-10;  // lambda / lambda_max below: singular
constexpr double kUndeterminedRatio = 100.0;   // sigma / best sigma above: not determined
constexpr double kWeakRatio = 3.0;             // sigma / best sigma above: weak

std::string Format(const char* fmt, double a) {
  char buf[400];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

std::string DegPerHour(double sigma_radps) {
  if (!std::isfinite(sigma_radps)) return "unbounded";
  const double s = sigma_radps * units::kRadPerSecToDegPerHour;
  return Format(s < 0.01 ? "%.4f deg/h" : (s < 1.0 ? "%.3f deg/h" : "%.2f deg/h"), s);
}

double WrapPi(double a) {
  while (a > units::kPi) a -= 2.0 * units::kPi;
  while (a < -units::kPi) a += 2.0 * units::kPi;
  return a;
}

}  // namespace

double HeadingOf(const Mat3& C_n_b) { return std::atan2(C_n_b(0, 1), C_n_b(1, 1)); }

FlightExcitation MeasureExcitation(const Flight& flight, const std::vector<TimeNs>& t_ns,
                                   const std::vector<double>& heading_rad) {
  FlightExcitation x;
  x.duration_s = flight.DurationS();
  x.schuler_periods = x.duration_s / kSchulerPeriodS;

  // Turns from the INS heading at the epochs.
  bool in_turn = false;
  double turn_s = 0.0, turn_change = 0.0;
  auto close_turn = [&]() {
    if (in_turn && turn_s >= kMinTurnS) {
      ++x.turns;
      x.heading_change_deg += std::abs(turn_change) * units::kRadToDeg;
    }
    in_turn = false;
    turn_s = turn_change = 0.0;
  };
  for (size_t k = 1; k < t_ns.size() && k < heading_rad.size(); ++k) {
    const double dt = DtSeconds(t_ns[k - 1], t_ns[k]);
    if (dt <= 0.0) continue;
    const double dh = WrapPi(heading_rad[k] - heading_rad[k - 1]);
    const double rate_deg_s = std::abs(dh / dt) * units::kRadToDeg;
    x.max_turn_rate_deg_s = std::max(x.max_turn_rate_deg_s, rate_deg_s);
    if (rate_deg_s > kTurnRateDegS) {
      in_turn = true;
      turn_s += dt;
      turn_change += dh;
    } else {
      close_turn();
    }
  }
  close_turn();

  // Speed and horizontal acceleration from GNSS, differenced over >= 1 s (noise / sqrt(2) / 1 s).
  if (!flight.gnss.empty()) {
    x.min_speed_mps = std::numeric_limits<double>::infinity();
    size_t j = 0;
    for (size_t i = 0; i < flight.gnss.size(); ++i) {
      const double v = flight.gnss[i].v_n.head<2>().norm();
      x.min_speed_mps = std::min(x.min_speed_mps, v);
      x.max_speed_mps = std::max(x.max_speed_mps, v);
      const double dt = DtSeconds(flight.gnss[j].t_ns, flight.gnss[i].t_ns);
      if (dt < 1.0 - 1e-6) continue;
      if (dt < 3.0) {  // a longer gap (outage) says nothing about the acceleration
        const double a = (flight.gnss[i].v_n - flight.gnss[j].v_n).head<2>().norm() / dt;
        x.max_horizontal_accel_mps2 = std::max(x.max_horizontal_accel_mps2, a);
        if (a > kAccelThresholdMps2) x.accelerating_s += dt;
      }
      j = i;
    }
  }
  return x;
}

std::string DescribeBodyDirection(const Vec3& a) {
  static const char* kAxisName[3] = {"body x (right)", "body y (nose)", "body z (up)"};
  static const char* kAxis[3] = {"x", "y", "z"};
  int imax = 0;
  a.cwiseAbs().maxCoeff(&imax);
  if (std::abs(a(imax)) > 0.95) return kAxisName[imax];
  std::string s;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(a(i)) < 0.1) continue;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.2f %s", s.empty() ? "" : (a(i) < 0 ? " - " : " + "),
                  s.empty() ? a(i) : std::abs(a(i)), kAxis[i]);
    s += buf;
  }
  return s + " (body)";
}

DriftObservability AnalyseDriftObservability(const Eigen::Matrix3d& info,
                                             const Eigen::Matrix3d& info_prior,
                                             const FlightExcitation& ex) {
  DriftObservability out;
  out.excitation = ex;
  std::vector<std::string>& L = out.lines;
  if (!info.allFinite()) {
    out.rank_deficient = true;
    for (int i = 0; i < 3; ++i) {
      out.directions[i].axis_b = Vec3::Unit(i);
      out.directions[i].sigma_radps = std::numeric_limits<double>::infinity();
      out.directions[i].status = DriftDirection::Status::kUndetermined;
      out.directions[i].numerically_singular = true;
    }
    L.push_back(
        "The error states are not determined even for known drifts (no prior on e_0 and no "
        "information in the flight): no drift direction can be assessed.");
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (info + info.transpose()));
  const Eigen::Vector3d lambda = es.eigenvalues();  // ascending
  const double lmax = lambda(2);
  for (int i = 0; i < 3; ++i) {
    const int k = 2 - i;  // largest information first
    DriftDirection& d = out.directions[i];
    Vec3 v = es.eigenvectors().col(k);
    int imax = 0;
    v.cwiseAbs().maxCoeff(&imax);
    if (v(imax) < 0.0) v = -v;
    d.axis_b = v;
    const double l = lambda(k);
    if (!(lmax > 0.0) || !(l > kNumericalZeroRatio * lmax)) {
      d.sigma_radps = std::numeric_limits<double>::infinity();
      d.status = DriftDirection::Status::kUndetermined;
      d.numerically_singular = true;
      out.rank_deficient = true;
      continue;
    }
    d.sigma_radps = 1.0 / std::sqrt(l);
    d.prior_share = std::clamp(v.dot(info_prior * v) / l, 0.0, 1.0);
    const double ratio = d.sigma_radps / out.directions[0].sigma_radps;
    if (d.prior_share > 0.5) {
      d.status = DriftDirection::Status::kPriorLimited;
    } else if (ratio > kUndeterminedRatio) {
      d.status = DriftDirection::Status::kUndetermined;
      out.rank_deficient = true;
    } else if (ratio > kWeakRatio) {
      d.status = DriftDirection::Status::kWeak;
    }
  }

  L.push_back(
      "Drift observability (eigen-decomposition of the drift information, error states "
      "marginalised):");
  for (const DriftDirection& d : out.directions) {
    std::string s = "  " + DescribeBodyDirection(d.axis_b) + ": sigma " + DegPerHour(d.sigma_radps);
    switch (d.status) {
      case DriftDirection::Status::kWell:
        s += ", well determined";
        break;
      case DriftDirection::Status::kWeak:
        s += Format(", weakly determined (%.0f times the best direction's sigma)",
                    d.sigma_radps / out.directions[0].sigma_radps);
        break;
      case DriftDirection::Status::kPriorLimited:
        s += Format(", limited by the drift prior (%.0f %% of its information)",
                    100.0 * d.prior_share);
        break;
      case DriftDirection::Status::kUndetermined:
        s += d.numerically_singular
                 ? ", NOT DETERMINED by this flight (rank deficient)"
                 : Format(
                       ", NOT DETERMINED by this flight (%.0f times the best direction's "
                       "sigma: practically rank deficient)",
                       d.sigma_radps / out.directions[0].sigma_radps);
        break;
    }
    L.push_back(s);
  }
  const DriftDirection& weakest = out.directions[2];
  L.push_back("Weakest direction: " + DescribeBodyDirection(weakest.axis_b) + ", sigma " +
              DegPerHour(weakest.sigma_radps) + ".");

  char buf[400];
  std::snprintf(buf, sizeof buf,
                "The flight: %.1f min (%.2f Schuler periods), %d turn%s totalling %.0f deg of "
                "heading change (max %.1f deg/s), horizontal speed %.1f-%.1f m/s, max horizontal "
                "acceleration %.2f m/s^2 (%.0f s above %.1f m/s^2).",
                ex.duration_s / 60.0, ex.schuler_periods, ex.turns, ex.turns == 1 ? "" : "s",
                ex.heading_change_deg, ex.max_turn_rate_deg_s, ex.min_speed_mps, ex.max_speed_mps,
                ex.max_horizontal_accel_mps2, ex.accelerating_s, kAccelThresholdMps2);
  L.push_back(buf);

  // Why: one explanation for each kind of direction that is not well determined.
  const bool manoeuvres = ex.turns > 0 || ex.accelerating_s > 30.0;
  bool said_vertical = false, said_horizontal = false;
  for (int i = 2; i >= 0; --i) {
    const DriftDirection& d = out.directions[i];
    const bool weak = d.status != DriftDirection::Status::kWell || i == 2;
    if (!weak) continue;
    if (std::abs(d.axis_b.z()) > 0.7) {
      if (said_vertical) continue;
      said_vertical = true;
      L.push_back(
          manoeuvres
              ? "The vertical drift is seen through the heading error it builds, which reaches "
                "the velocity only with horizontal acceleration: the turns and speed changes of "
                "this flight excite it; more of them would determine it better."
              : "The vertical drift is seen through the heading error it builds, which reaches "
                "the velocity only with horizontal acceleration (turns, speed changes): this "
                "flight has none, so only the slow Earth-rate coupling over its length "
                "determines it.");
    } else {
      if (said_horizontal) continue;
      said_horizontal = true;
      L.push_back(
          manoeuvres
              ? "Horizontal drifts tilt the platform and show at once in the velocity error "
                "(g Phi); the heading changes separate the across-track drift from a heading "
                "error."
              : "Without turns a heading error PhiUP tilts the platform like an east-axis drift "
                "of Omega cos(lat) PhiUP, so the horizontal drift across the (constant) heading "
                "is confounded with the initial heading error and rests on its prior: a heading "
                "change would separate them.");
    }
  }
  if (ex.schuler_periods < 0.5) {
    L.push_back(
        Format("The flight lasts %.2f Schuler periods (84.4 min): the drift responses have not "
               "completed an oscillation, so drifts and initial tilts separate less well than in a "
               "longer flight.",
               ex.schuler_periods));
  }
  for (const DriftDirection& d : out.directions) {
    if (d.status != DriftDirection::Status::kUndetermined) continue;
    L.push_back("RANK DEFICIENT: " + DescribeBodyDirection(d.axis_b) +
                (d.numerically_singular
                     ? " is not determined at all by this flight; the axes it involves are "
                       "reported as not estimated (NaN)."
                     : " is practically not determined by this flight (sigma " +
                           DegPerHour(d.sigma_radps) +
                           "); its estimate is kept but means little without a prior."));
  }
  return out;
}

}  // namespace driftlab::solvers
