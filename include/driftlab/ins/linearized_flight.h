// The flight as a linear error-state system: along the free-inertial run (with a given gyro
// correction and initial state) the error model is discretised between epochs and the
// velocity mismatches z = V_INS - V_GNSS are collected. The Kalman filter with its RTS pass and
// the batch smoother all consume this one description, so they solve the same problem.
//
//   x_k = A_k x_{k-1} + w_k,  w_k ~ N(0, Qd_k);   z_k = H x_k + v_k,  v_k ~ N(0, R_k)
// with x = [dVE, dVN, PhiE, PhiN, PhiUP, wx, wy, wz (, bx, by)] (see error_model.h).
#pragma once

#include <vector>

#include "driftlab/core/flight.h"
#include "driftlab/ins/error_model.h"
#include "driftlab/ins/packed_matrices.h"
#include "driftlab/ins/strapdown.h"

namespace driftlab {

/// One epoch of the linear system; its A_k and Qd_k are kept by the LinearizedFlight, packed.
struct LinearizedEpoch {
  TimeNs t_ns = 0;  ///< GNSS time of validity, or a prediction-only instant
  bool has_measurement = false;
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  ///< V_INS - V_GNSS (E, N), m/s
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  Mat3 C_n_b = Mat3::Identity();  ///< INS attitude at the epoch
  size_t gnss_index = 0;          ///< index into flight.gnss (valid with has_measurement)
};

struct LinearizeOptions {
  ErrorModelOptions model;
  double propagation_interval_s = 0.1;  ///< longest step of one discretisation
  double max_prediction_gap_s = 1.0;    ///< without GNSS, a prediction-only epoch this often
  Vec3 drift_b = Vec3::Zero();          ///< gyro correction applied in the mechanization
  Vec3 accel_bias_b = Vec3::Zero();     ///< accelerometer correction applied
  NavState initial;                     ///< the mechanization's initial state
};

/// The epochs, and for each the transition A_k from the previous epoch (the initial time for
/// k = 0) and the process noise Qd_k accumulated over that interval, stored at the state's size
/// (ins/packed_matrices.h: A column by column, Qd as its upper triangle; 800 bytes an epoch for
/// 8 states, 1240 for 10, where two bounded-dynamic ErrMat took 1632 whatever the size). Nothing
/// is rounded: Transition() gives back the very matrices that were pushed.
struct LinearizedFlight {
  ErrorModelOptions model;
  TimeNs t0_ns = 0;
  /// Add epochs with Push (which keeps A and Qd beside them); their fields may be edited.
  std::vector<LinearizedEpoch> epochs;
  int num_states() const { return model.num_states(); }

  /// Appends epoch k = epochs.size() with its transition A and noise Qd, both
  /// num_states() square, Qd exactly symmetric (std::logic_error otherwise).
  void Push(const LinearizedEpoch& epoch, const ErrMat& A, const ErrMat& Qd);
  /// A_k and (unless Qd is null) Qd_k of epoch k; std::out_of_range past the last pushed epoch.
  void Transition(size_t k, ErrMat* A, ErrMat* Qd) const;
  /// The same into column-major num_states() square arrays (either may be null).
  void LoadTransition(size_t k, double* A, double* Qd) const;
  ErrMat A(size_t k) const;
  ErrMat Qd(size_t k) const;
  /// Frees the epochs and their matrices.
  void Release();

 private:
  PackedRecords transitions_{1};  ///< per epoch: A (n x n), Qd upper triangle
};

/// Whether a prediction-only epoch is due at t_ns: max_gap_s since the last epoch and no GNSS
/// epoch (flight.gnss[next_gnss]) falling in this IMU step. Shared by Linearize and the
/// filters that drive the mechanization themselves, so both place epochs alike.
bool PredictionEpochDue(const Flight& flight, size_t next_gnss, TimeNs last_epoch_ns, TimeNs t_ns,
                        double max_gap_s);

/// Run the mechanization and build the linear system.
LinearizedFlight Linearize(const Flight& flight, const LinearizeOptions& options);

/// Accumulates the discretised error model over IMU steps: the shared piece of Linearize and of
/// filters that must drive the mechanization themselves (closed loop).
class ErrorModelPropagator {
 public:
  ErrorModelPropagator(const ErrorModelOptions& model, double propagation_interval_s);
  /// After each IMU step of `ins` (dt seconds long).
  void AddImuStep(const Strapdown& ins, double dt);
  /// Close the current interval: returns the transition and noise since the last Take().
  void Take(const Strapdown& ins, ErrMat* A, ErrMat* Qd);
  double pending_s() const { return pending_dt_ + acc_dt_; }

 private:
  void FlushSub(const Strapdown& ins);
  ErrorModelOptions model_;
  double interval_s_;
  int n_;
  Vec3 sum_f_dt_ = Vec3::Zero();
  double pending_dt_ = 0.0;  // in the current sub-interval
  double acc_dt_ = 0.0;      // folded into A_acc_
  ErrMat A_acc_, Q_acc_;
};

}  // namespace driftlab
