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

// m = Cᵀ(q, q̇) q̇ − g(q) − τ_f(q̇): u without τ.
void MomentumObserver::model_terms(const VectorXd& q, const VectorXd& qd, const VectorXd& pi, VectorXd& m) {
  const int n = model_.dof;
  m.resize(n);
  work_.resize(n);
  model_.coriolis_transpose_times(q.data(), qd.data(), pi.data(), qd.data(), m.data());
  model_.gravity(q.data(), pi.data(), work_.data());
  m -= work_;
  if (friction_.any()) {
    friction_.torques(qd, pi, work_);
    m -= work_;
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
  // ū: the model's terms by the trapezoid; τ likewise when sampled, as held otherwise.
  ubar_ = 0.5 * (terms_prev_ + terms_);
  if (torque_ == TorqueSignal::held) ubar_ += tau;
  else ubar_ += 0.5 * (tau_prev_ + tau);
  integral_next_ = integral_ + dt * (ubar_ + r_);
  p_next_.noalias() = B_ * qd;
  r_next_ = K_.cwiseProduct(p_next_ - p0_ - integral_next_);
  if (!r_next_.allFinite())
    throw std::runtime_error(fmt::format("momentum observer: the residual is not finite at t = {:.6g} s", t));
  r_.swap(r_next_);
  p_.swap(p_next_);
  integral_.swap(integral_next_);
  terms_prev_.swap(terms_);
  tau_prev_ = tau;
  t_ = t;
  return r_;
}

bool MomentumObserver::external_force(const MatrixXd& J, VectorXd& F) {
  if (J.cols() != model_.dof) throw std::invalid_argument("momentum observer: J has the wrong number of columns");
  JJt_.noalias() = J * J.transpose();
  llt_.compute(JJt_);
  if (llt_.info() != Eigen::Success) return false;
  Jr_.noalias() = J * r_;
  F = llt_.solve(Jr_);
  return F.allFinite();
}

}  // namespace dynreg::control
