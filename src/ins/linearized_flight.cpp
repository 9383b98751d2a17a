#include "driftlab/ins/linearized_flight.h"

#include <stdexcept>
#include <string>

#include "driftlab/core/earth.h"
#include "driftlab/ins/ins_runner.h"

namespace driftlab {

namespace {

/// Epochs per block of packed transitions: 4096 x 800 bytes = 3.3 MB for 8 states.
constexpr size_t kEpochsPerBlock = 4096;

}  // namespace

void LinearizedFlight::Push(const LinearizedEpoch& epoch, const ErrMat& A, const ErrMat& Qd) {
  const int n = num_states();
  if (A.rows() != n || A.cols() != n || Qd.rows() != n || Qd.cols() != n)
    throw std::logic_error("LinearizedFlight::Push: A or Qd is not " + std::to_string(n) +
                           " square");
  if (!IsExactlySymmetric(Qd))
    throw std::logic_error("LinearizedFlight::Push: Qd is not exactly symmetric");
  if (epochs.size() != transitions_.size())
    throw std::logic_error("LinearizedFlight::Push: epochs added without their transitions");
  const size_t stride = static_cast<size_t>(n) * n + PackedTriangleSize(n);
  if (transitions_.stride() != stride) {
    if (!transitions_.empty())
      throw std::logic_error("LinearizedFlight::Push: the state size changed");
    transitions_ = PackedRecords(stride, kEpochsPerBlock);
  }
  double* r = transitions_.Append();
  PackSquare(A, n, r);
  PackUpper(Qd, n, r + static_cast<size_t>(n) * n);
  epochs.push_back(epoch);
}

void LinearizedFlight::LoadTransition(size_t k, double* A, double* Qd) const {
  const int n = num_states();
  const double* r = transitions_.at(k);
  if (A != nullptr) UnpackSquare(r, n, A);
  if (Qd != nullptr) UnpackSymmetric(r + static_cast<size_t>(n) * n, n, Qd);
}

void LinearizedFlight::Transition(size_t k, ErrMat* A, ErrMat* Qd) const {
  const int n = num_states();
  if (A != nullptr) A->resize(n, n);
  if (Qd != nullptr) Qd->resize(n, n);
  LoadTransition(k, A != nullptr ? A->data() : nullptr, Qd != nullptr ? Qd->data() : nullptr);
}

ErrMat LinearizedFlight::A(size_t k) const {
  ErrMat M;
  Transition(k, &M, nullptr);
  return M;
}

ErrMat LinearizedFlight::Qd(size_t k) const {
  ErrMat M;
  Transition(k, nullptr, &M);
  return M;
}

void LinearizedFlight::Release() {
  std::vector<LinearizedEpoch>().swap(epochs);
  transitions_.clear();
}

ErrorModelPropagator::ErrorModelPropagator(const ErrorModelOptions& model,
                                           double propagation_interval_s)
    : model_(model), interval_s_(propagation_interval_s), n_(model.num_states()) {
  A_acc_ = ErrMat::Identity(n_, n_);
  Q_acc_ = ErrMat::Zero(n_, n_);
}

void ErrorModelPropagator::AddImuStep(const Strapdown& ins, double dt) {
  sum_f_dt_ += ins.f_n() * dt;
  pending_dt_ += dt;
  if (pending_dt_ >= interval_s_ - 1e-9) FlushSub(ins);
}

void ErrorModelPropagator::FlushSub(const Strapdown& ins) {
  if (pending_dt_ <= 0.0) return;
  const NavState& s = ins.state();
  LinearizationPoint p;
  p.lat_rad = s.lat_rad;
  p.h_m = s.h_m;
  p.v_n = s.v_n;
  p.f_n = sum_f_dt_ / pending_dt_;
  p.C_n_b = s.C_n_b();
  p.gravity_mps2 = earth::NormalGravity(s.lat_rad, s.h_m);
  ErrMat F, Qc, A, Qd;
  ContinuousModel(model_, p, &F, &Qc);
  Discretize(F, Qc, pending_dt_, &A, &Qd);
  A_acc_ = A * A_acc_;
  Q_acc_ = A * Q_acc_ * A.transpose() + Qd;
  acc_dt_ += pending_dt_;
  pending_dt_ = 0.0;
  sum_f_dt_.setZero();
}

void ErrorModelPropagator::Take(const Strapdown& ins, ErrMat* A, ErrMat* Qd) {
  FlushSub(ins);
  *A = A_acc_;
  *Qd = 0.5 * (Q_acc_ + Q_acc_.transpose());
  A_acc_.setIdentity(n_, n_);
  Q_acc_.setZero(n_, n_);
  acc_dt_ = 0.0;
}

bool PredictionEpochDue(const Flight& flight, size_t next_gnss, TimeNs last_epoch_ns, TimeNs t_ns,
                        double max_gap_s) {
  if (DtSeconds(last_epoch_ns, t_ns) < max_gap_s - 1e-9) return false;
  return !(next_gnss < flight.gnss.size() && flight.gnss[next_gnss].t_ns <= t_ns);
}

namespace {

class LinearizingObserver : public InsObserver {
 public:
  LinearizingObserver(const Flight& f, const LinearizeOptions& o, LinearizedFlight* out)
      : flight_(f), opt_(o), out_(out), prop_(o.model, o.propagation_interval_s) {
    last_epoch_ns_ = f.initial.t_ns;
    prev_ns_ = f.initial.t_ns;
  }
  void OnImu(Strapdown& ins, const ImuSample& s) override {
    prop_.AddImuStep(ins, DtSeconds(prev_ns_, s.t_ns));
    prev_ns_ = s.t_ns;
    // Prediction-only epochs through GNSS gaps.
    if (PredictionEpochDue(flight_, next_gnss_, last_epoch_ns_, s.t_ns, opt_.max_prediction_gap_s))
      Emit(ins, s.t_ns, nullptr, nullptr, 0);
  }
  void OnGnss(Strapdown& ins, const GnssSample& g, const NavState& at) override {
    Emit(ins, g.t_ns, &g, &at, next_gnss_);
    ++next_gnss_;
  }

 private:
  void Emit(Strapdown& ins, TimeNs t_ns, const GnssSample* g, const NavState* at, size_t index) {
    LinearizedEpoch e;
    e.t_ns = t_ns;
    prop_.Take(ins, &A_, &Qd_);
    e.C_n_b = ins.state().C_n_b();
    if (g) {
      e.has_measurement = true;
      e.z = (at->v_n - g->v_n).head<2>();
      e.R = Eigen::Matrix2d::Identity() * g->sigma_v_mps * g->sigma_v_mps;
      e.gnss_index = index;
    }
    out_->Push(e, A_, Qd_);
    last_epoch_ns_ = t_ns;
  }

  const Flight& flight_;
  const LinearizeOptions& opt_;
  LinearizedFlight* out_;
  ErrorModelPropagator prop_;
  TimeNs last_epoch_ns_, prev_ns_;
  size_t next_gnss_ = 0;
  ErrMat A_, Qd_;  // the interval just closed
};

}  // namespace

LinearizedFlight Linearize(const Flight& flight, const LinearizeOptions& o) {
  LinearizedFlight out;
  out.model = o.model;
  out.t0_ns = o.initial.t_ns;
  out.epochs.reserve(flight.gnss.size() + 16);
  Strapdown ins(o.initial);
  ins.SetGyroDrift(o.drift_b);
  ins.SetAccelBias(o.accel_bias_b);
  LinearizingObserver obs(flight, o, &out);
  RunInertial(flight, ins, &obs);
  return out;
}

}  // namespace driftlab
