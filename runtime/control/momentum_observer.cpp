#include "control/momentum_observer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace dynreg::control {

MomentumObserver::MomentumObserver(const RobotModel& model, VectorXd gain, TorqueSignal torque)
    : model_(model), friction_(model), K_(std::move(gain)), torque_(torque) {
  if (!model_.coriolis_transpose_times || !model_.mass_matrix || !model_.gravity)
    throw std::invalid_argument(fmt::format("momentum observer: {} has no coriolis_transpose_times", model_.name));
  if (K_.size() != model_.dof)
    throw std::invalid_argument(fmt::format("momentum observer: {} gains for {} joints", K_.size(), model_.dof));
  for (int j = 0; j < K_.size(); ++j)
    if (!(K_[j] > 0) || !std::isfinite(K_[j]))
      throw std::invalid_argument(fmt::format("momentum observer: gain K{} = {} is not a positive number", j + 1, K_[j]));
}

// m = Cᵀ(q, q̇) q̇ − g(q) − τ_f(q̇): u without τ. (Loops over n here and below: for the few
// joints of an arm they are faster than Eigen's dynamic-size expressions.)
void MomentumObserver::model_terms(const VectorXd& q, const VectorXd& qd, const VectorXd& pi, VectorXd& m) {
  const int n = model_.dof;
  m.resize(n);
  work_.resize(n);
  model_.coriolis_transpose_times(q.data(), qd.data(), pi.data(), qd.data(), m.data());
  model_.gravity(q.data(), pi.data(), work_.data());
  for (int j = 0; j < n; ++j) m[j] -= work_[j];
  if (friction_.any()) {
    friction_.torques(qd, pi, work_);
    for (int j = 0; j < n; ++j) m[j] -= work_[j];
  }
}

const VectorXd& MomentumObserver::update(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& tau,
                                         const VectorXd& pi) {
  const int n = model_.dof;
  if (q.size() != n || qd.size() != n || tau.size() != n || pi.size() != model_.num_base)
    throw std::invalid_argument("momentum observer: q, qd, tau or pi has the wrong size");
  if (!std::isfinite(t) || !q.allFinite() || !qd.allFinite() || !pi.allFinite() || (!tau.allFinite() && (started_ || torque_ == TorqueSignal::sampled)))
    throw std::runtime_error(fmt::format("momentum observer: a non-finite input at t = {:.6g} s", t));
  B_.resize(n, n);
  model_.mass_matrix(q.data(), pi.data(), B_.data());  // symmetric: the storage order does not matter
  if (!started_) {
    p_.noalias() = B_ * qd;
    p0_ = p_;
    integral_.setZero(n);
    r_.setZero(n);
    model_terms(q, qd, pi, terms_prev_);
    tau_prev_ = tau;
    t_ = t;
    started_ = true;
    return r_;
  }
  const double dt = t - t_;
  if (!(dt > 0)) throw std::runtime_error(fmt::format("momentum observer: time does not increase at t = {:.6g} s", t));
  for (int j = 0; j < n; ++j)
    if (K_[j] * dt > 1.0)
      throw std::runtime_error(fmt::format("momentum observer: K{} dt = {:.3g} > 1 at t = {:.6g} s (step {:.3g} s): lower the gain",
                                           j + 1, K_[j] * dt, t, dt));
  model_terms(q, qd, pi, terms_);
  integral_next_.resize(n), p_next_.resize(n), r_next_.resize(n);
  const bool held = torque_ == TorqueSignal::held;
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    double p = 0;
    for (int j = 0; j < n; ++j) p += B_(i, j) * qd[j];
    // ū: the model's terms by the trapezoid; τ likewise when sampled, as held otherwise.
    const double u = 0.5 * (terms_prev_[i] + terms_[i]) + (held ? tau[i] : 0.5 * (tau_prev_[i] + tau[i]));
    integral_next_[i] = integral_[i] + dt * (u + r_[i]);
    p_next_[i] = p;
    r_next_[i] = K_[i] * (p - p0_[i] - integral_next_[i]);
    finite = finite && std::isfinite(r_next_[i]);
  }
  if (!finite) throw std::runtime_error(fmt::format("momentum observer: the residual is not finite at t = {:.6g} s", t));
  r_.swap(r_next_);
  p_.swap(p_next_);
  integral_.swap(integral_next_);
  terms_prev_.swap(terms_);
  tau_prev_ = tau;
  t_ = t;
  return r_;
}

namespace {

// F = (J Jᵀ)⁻¹ J r for an M x n J, M fixed (3 or 6: no heap, no dynamic-size products).
template <int M>
bool external_force_fixed(const MatrixXd& J, const VectorXd& r, VectorXd& F) {
  Eigen::Matrix<double, M, M> A;
  Eigen::Matrix<double, M, 1> b;
  for (int a = 0; a < M; ++a) {
    b[a] = 0;
    for (Eigen::Index k = 0; k < J.cols(); ++k) b[a] += J(a, k) * r[k];
    for (int c = 0; c <= a; ++c) {
      double s = 0;
      for (Eigen::Index k = 0; k < J.cols(); ++k) s += J(a, k) * J(c, k);
      A(a, c) = A(c, a) = s;
    }
  }
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(A);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix<double, M, 1> x = llt.solve(b);
  if (!x.allFinite()) return false;
  F = x;
  return true;
}

}  // namespace

bool MomentumObserver::external_force(const MatrixXd& J, VectorXd& F) {
  if (J.cols() != model_.dof) throw std::invalid_argument("momentum observer: J has the wrong number of columns");
  if (J.rows() == 3) return external_force_fixed<3>(J, r_, F);
  if (J.rows() == 6) return external_force_fixed<6>(J, r_, F);
  JJt_.noalias() = J * J.transpose();
  llt_.compute(JJt_);
  if (llt_.info() != Eigen::Success) return false;
  Jr_.noalias() = J * r_;
  const VectorXd x = llt_.solve(Jr_);
  if (!x.allFinite()) return false;
  F = x;
  return true;
}

}  // namespace dynreg::control
