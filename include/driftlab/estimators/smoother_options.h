// Options of the batch least-squares smoother (method 3, solvers/), YAML `smoother:`.
// Declared in the core so the flight loader can validate them without linking Ceres.
// Human units in the keys; the smoother converts them once (see docs/math/smoother.md).
#pragma once

#include <string>

#include "driftlab/ins/error_model.h"

namespace driftlab {

/// Where the per-epoch process noise Q_k of the dynamics factors comes from.
enum class SmootherProcessNoise {
  kFromImu,  ///< Q_k discretised from the gyro ARW and accelerometer VRW below (default)
  kZero,     ///< Q = 0: only e_0 and the constant drifts are unknown (the design card's fit)
};

/// How the uncertainty of the drifts and e_0 is computed: the O(N) block elimination of J^T J
/// along the chain (default), or ceres::Covariance (SPARSE_QR on SuiteSparse): the same numbers
/// to 1e-6 (tested), the elimination several times faster (0.3 s against 1.5-2.1 s on an hour).
enum class SmootherCovariance { kCeres, kElimination };

/// Which problem the smoother solves (docs/math/factor_graph.md).
enum class SmootherFormulation {
  /// One linear error-state system along a free-inertial run, re-linearised by re-running it
  /// (single shooting); exactly the Kalman filter's model, so it is the RTS cross-check.
  kLinear,
  /// A nonlinear factor graph: a navigation state per node, IMU preintegration factors between
  /// nodes, one constant bias block (solvers/factor_graph_smoother.h). The default. With
  /// process_noise: zero the smoother runs the linear formulation (the Q = 0 fit is its model).
  kFactorGraph,
};

/// Robust loss on the whitened GNSS velocity residual (scale in sigmas of that residual).
enum class SmootherRobustLoss { kNone, kHuber, kCauchy };

/// factor_graph: whether the flight's two halves are solved apart to check that the drift is
/// constant (solvers/drift_constancy.h). auto: for drift priors of kConstancyCheckPriorDegH or
/// more, the MEMS and industrial units whose drift moves with warm-up and temperature.
enum class SmootherConstancyCheck { kAuto, kOn, kOff };
constexpr double kConstancyCheckPriorDegH = 100.0;

/// Ceres solver settings (YAML `smoother.solver:`). The factors are linear, so with a large
/// initial trust region Levenberg-Marquardt takes Gauss-Newton steps and one step solves a
/// problem without robust loss.
struct SmootherSolverOptions {
  int max_num_iterations = 50;
  double function_tolerance = 1e-9;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  double initial_trust_region_radius = 1e12;
  int num_threads = 1;
};

struct SmootherOptions {
  SmootherFormulation formulation = SmootherFormulation::kFactorGraph;
  /// factor_graph: the shortest time between nodes; 0 = a node at every GNSS epoch. GNSS epochs
  /// between nodes are factors on the preceding node through a partial preintegration. 1 s by
  /// default: at 10-Hz GNSS a node per epoch costs 5x the time and memory for the same drifts
  /// (docs/math/factor_graph.md, "Cost").
  double node_interval_s = 1.0;
  /// factor_graph: GNSS position factors (horizontal and height) beside the velocity factors.
  /// Without them the height still has a GNSS height factor (as the damped vertical channel).
  bool use_gnss_position = false;

  // --- model (the same error model the Kalman filter uses, ins/error_model.h) ---
  ErrorModelKind model = ErrorModelKind::kFull;         ///< full | paper
  DriftProjection projection = DriftProjection::kFull;  ///< full | heading_only
  bool accel_bias_states = true;  ///< + horizontal accel biases (as the filter; false: 8 states)
  SmootherProcessNoise process_noise = SmootherProcessNoise::kFromImu;
  double arw_deg_per_sqrt_h = 0.005;    ///< gyro angle random walk (from_imu)
  double vrw_mps_per_sqrt_h = 0.01;     ///< accelerometer velocity random walk (from_imu)
  double propagation_interval_s = 0.1;  ///< longest step of one discretisation
  double max_prediction_gap_s = 1.0;    ///< prediction-only epochs through GNSS gaps

  // --- prior on the initial error e_0 and on the constant block; 0 = no prior ---
  double prior_velocity_sigma_mps = 0.5;
  double prior_tilt_sigma_deg = 1.0;
  double prior_heading_sigma_deg = 5.0;
  double prior_drift_sigma_deg_per_h = 0.0;  ///< none by default: the data must decide
  /// With accel_bias_states; 0 = none (then a straight flight cannot tell them from the tilt).
  double prior_accel_bias_sigma_mps2 = 0.01;

  // --- measurement ---
  SmootherRobustLoss robust_loss = SmootherRobustLoss::kHuber;
  double robust_loss_scale = 3.0;  ///< in sigmas of the whitened 2-D residual

  // --- iteration (Gauss-Newton on the nonlinear problem) ---
  int max_iterations = 10;                  ///< relinearisations
  double drift_tolerance_deg_per_h = 1e-3;  ///< stop when the drift update is below this ...
  /// ... or when the whole step [e_0; c] is below this many sigmas of its own uncertainty
  /// (Mahalanobis norm with the marginal information; 0 = drift tolerance only).
  double step_tolerance_sigma = 0.05;
  /// Trust region of the iteration: a step that would change the initial attitude by more than
  /// this is re-solved with a damping prior of this sigma on the attitude step (0 = never).
  /// Keeps a strained first linearisation of a weakly observable flight from running along
  /// the heading / east-drift valley; inactive at the final, converged solve.
  double max_attitude_step_deg = 2.0;

  SmootherCovariance covariance = SmootherCovariance::kElimination;
  SmootherSolverOptions solver;
  SmootherConstancyCheck constancy_check = SmootherConstancyCheck::kAuto;

  /// The check runs: on, or auto with a drift prior of kConstancyCheckPriorDegH or more.
  bool ConstancyCheckRuns() const {
    return formulation == SmootherFormulation::kFactorGraph &&
           (constancy_check == SmootherConstancyCheck::kOn ||
            (constancy_check == SmootherConstancyCheck::kAuto &&
             prior_drift_sigma_deg_per_h >= kConstancyCheckPriorDegH));
  }

  /// The error model the smoother linearises with (noise densities in SI, constant drifts).
  ErrorModelOptions ErrorModel() const;
  bool Validate(std::string* why) const;
};

}  // namespace driftlab
