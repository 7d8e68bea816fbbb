#include "control/contact_simulator.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace dynreg::control {

ContactSimulator::ContactSimulator(const Manipulator& arm, VectorXd pi_true, CompliantPlane plane, int substeps)
    : arm_(arm), pi_(std::move(pi_true)), plane_(std::move(plane)), substeps_(substeps) {
  if (pi_.size() != arm_.num_base()) throw std::invalid_argument("simulator: pi_true has the wrong size");
  if (substeps_ < 1) throw std::invalid_argument("simulator: substeps must be at least 1");
  plane_.validate();
  reset({VectorXd::Zero(arm_.dof()), VectorXd::Zero(arm_.dof())});
}

void ContactSimulator::reset(const ArmState& s, double t) {
  if (s.q.size() != arm_.dof() || s.qd.size() != arm_.dof()) throw std::invalid_argument("simulator: state size");
  state_ = s;
  q_ref_ = s.q;
  t_ = t;
}

CompliantPlane ContactSimulator::plane_at(double t) const {
  CompliantPlane p = plane_;
  if (x0_of_t_) p.x0 = x0_of_t_(t);
  return p;
}

VectorXd ContactSimulator::acceleration(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& tau) const {
  const Vector3d f = plane_at(t).force(arm_.position(q));
  VectorXd u = tau, qdd;
  if (f.squaredNorm() > 0.0) u -= arm_.jacobian(q).transpose() * f;
  // The generated forward dynamics: B by composite rigid bodies, L D L^T at fixed size.
  if (!arm_.forward_dynamics(q, qd, u, pi_, qdd)) {
    throw std::runtime_error(fmt::format("simulator: B(q) not positive definite at t = {:.5f} s", t));
  }
  return qdd;
}

void ContactSimulator::advance(const VectorXd& tau, double dt) {
  if (tau.size() != arm_.dof()) throw std::invalid_argument("simulator: tau has the wrong size");
  if (!tau.allFinite()) throw std::runtime_error(fmt::format("simulator: non-finite torque at t = {:.5f} s", t_));
  const double h = dt / substeps_;
  VectorXd q = state_.q, v = state_.qd;
  double t = t_;
  for (int i = 0; i < substeps_; ++i) {
    const VectorXd k1q = v, k1v = acceleration(t, q, v, tau);
    const VectorXd k2q = v + 0.5 * h * k1v, k2v = acceleration(t + 0.5 * h, q + 0.5 * h * k1q, k2q, tau);
    const VectorXd k3q = v + 0.5 * h * k2v, k3v = acceleration(t + 0.5 * h, q + 0.5 * h * k2q, k3q, tau);
    const VectorXd k4q = v + h * k3v, k4v = acceleration(t + h, q + h * k3q, k4q, tau);
    q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    t = t_ + (i + 1) * h;
  }
  if (!q.allFinite() || !v.allFinite()) {
    throw std::runtime_error(fmt::format("simulator: state became non-finite at t = {:.5f} s", t));
  }
  state_ = {q, v};
  t_ += dt;
}

double ContactSimulator::energy() const {
  return arm_.kinetic_energy(state_.q, state_.qd, pi_) + arm_.potential_energy(state_.q, pi_, q_ref_) +
         plane_at(t_).elastic_energy(position());
}

}  // namespace dynreg::control
