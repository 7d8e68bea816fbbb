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
  if (torque_ != TorqueSignal::sampled) throw std::invalid_argument("momentum observer: a held command goes to hold(), not update()");
  return advance(t, q, qd, &tau, pi);
}

const VectorXd& MomentumObserver::update(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& pi) {
  if (torque_ != TorqueSignal::held) throw std::invalid_argument("momentum observer: a sampled torque goes to update(t, q, qd, tau, pi)");
  if (started_ && !held_given_) throw std::invalid_argument("momentum observer: no command held since the last sample (hold())");
  const VectorXd& r = advance(t, q, qd, started_ ? &tau_prev_ : nullptr, pi);
  held_given_ = false;  // only once it succeeded: a refused sample leaves the observer as it was
  return r;
}

void MomentumObserver::hold(const VectorXd& tau) {
  if (torque_ != TorqueSignal::held) throw std::invalid_argument("momentum observer: hold() is for a held command");
  if (tau.size() != model_.dof) throw std::invalid_argument("momentum observer: tau has the wrong size");
  if (!tau.allFinite()) throw std::runtime_error("momentum observer: a non-finite command to hold");
  tau_prev_ = tau;
  held_given_ = true;
}

const VectorXd& MomentumObserver::advance(double t, const VectorXd& q, const VectorXd& qd, const VectorXd* tau,
                                          const VectorXd& pi) {
  const int n = model_.dof;
  if (q.size() != n || qd.size() != n || (tau && tau->size() != n) || pi.size() != model_.num_base)
    throw std::invalid_argument("momentum observer: q, qd, tau or pi has the wrong size");
  if (!std::isfinite(t) || !q.allFinite() || !qd.allFinite() || !pi.allFinite() || (tau && !tau->allFinite()))
    throw std::runtime_error(fmt::format("momentum observer: a non-finite input at t = {:.6g} s", t));
  const bool held = torque_ == TorqueSignal::held;
  B_.resize(n, n);
  model_.mass_matrix(q.data(), pi.data(), B_.data());  // symmetric: the storage order does not matter
  if (!started_) {
    p_.noalias() = B_ * qd;
    p0_ = p_;
    integral_.setZero(n);
    r_.setZero(n);
    model_terms(q, qd, pi, terms_prev_);
    if (!held) tau_prev_ = *tau;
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
  const VectorXd& tau_now = *tau;  // held: the command since the last sample (tau_prev_ itself)
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    double p = 0;
    for (int j = 0; j < n; ++j) p += B_(i, j) * qd[j];
    // ū: the model's terms by the trapezoid; τ likewise when sampled, as held otherwise.
    const double u = 0.5 * (terms_prev_[i] + terms_[i]) + (held ? tau_now[i] : 0.5 * (tau_prev_[i] + tau_now[i]));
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
  if (!held) tau_prev_ = tau_now;
  t_ = t;
  return r_;
}

namespace {

// F = (J Jᵀ)⁻¹ J r for an m x n J: M = m fixed (3 or 6: no heap, no dynamic-size products) or
// Eigen::Dynamic.
template <int M>
bool external_force_of(const MatrixXd& J, const VectorXd& r, VectorXd& F) {
  const Eigen::Index m = J.rows();
  Eigen::Matrix<double, M, M> A(m, m);
  Eigen::Matrix<double, M, 1> b(m);
  for (Eigen::Index a = 0; a < m; ++a) {
    b[a] = 0;
    for (Eigen::Index k = 0; k < J.cols(); ++k) b[a] += J(a, k) * r[k];
    for (Eigen::Index c = 0; c <= a; ++c) {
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

bool MomentumObserver::external_force(const MatrixXd& J, VectorXd& F) const {
  if (J.cols() != model_.dof) throw std::invalid_argument("momentum observer: J has the wrong number of columns");
  if (J.rows() == 3) return external_force_of<3>(J, r_, F);
  if (J.rows() == 6) return external_force_of<6>(J, r_, F);
  return external_force_of<Eigen::Dynamic>(J, r_, F);
}

}  // namespace dynreg::control
