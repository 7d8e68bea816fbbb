#include "control/signal_monitor.hpp"

#include <fmt/format.h>

namespace dynreg::control {

SignalMonitor::SignalMonitor(const Manipulator& arm, MonitorSettings settings, double Ts, double contact_threshold)
    : arm_(arm), settings_(std::move(settings)), Ts_(Ts), threshold_(contact_threshold) {}

void SignalMonitor::observe(const ControlStep& st) {
  if (!settings_.enabled) return;
  const VectorXd& pi_hat = st.pi_hat;
  // Momentum observer (update with the input of the previous period, then the residual now).
  const VectorXd p = arm_.mass_matrix(st.q, pi_hat) * st.qd;
  if (!started_) {
    p0_ = p;
    integral_ = VectorXd::Zero(arm_.dof());
    rho_ = VectorXd::Zero(arm_.dof());
    started_ = true;
  } else {
    integral_ += Ts_ * last_input_;
    rho_ = settings_.observer_gain * (p - p0_ - integral_);
  }
  last_input_ = st.tau + arm_.coriolis_matrix(st.q, st.qd, pi_hat).transpose() * st.qd - arm_.gravity(st.q, pi_hat) + rho_;
  f_hat_ = -arm_.jacobian(st.q).transpose().completeOrthogonalDecomposition().solve(rho_);

  const bool sensed = st.f.norm() > threshold_;
  if (sensed && !ever_contact_) {
    events_.push_back({st.t, MonitorEventKind::ContactSensed, fmt::format("contact force first sensed: {:.3f} N", st.f.norm())});
    ever_contact_ = true;
  } else if (sensed && !in_contact_ && ever_contact_) {
    events_.push_back({st.t, MonitorEventKind::ContactRegained, fmt::format("contact regained: {:.3f} N", st.f.norm())});
  } else if (!sensed && in_contact_) {
    ++losses_;
    events_.push_back({st.t, MonitorEventKind::ContactLost, "contact lost: force sensor reads no force; run continues"});
  }
  in_contact_ = sensed;

  const double fn_hat = settings_.normal.dot(f_hat_);
  if (ever_contact_ && !sensed && fn_hat > settings_.stuck_force) {
    if (suspicious_since_ < 0) suspicious_since_ = st.t;
    if (st.t - suspicious_since_ >= settings_.stuck_time - 1e-12) {
      const std::string msg = fmt::format(
          "force sensor stuck at zero? it reads {:.3g} N since t = {:.4f} s while the momentum observer estimates "
          "{:.1f} N along n (limit {:.1f} N for {:.3f} s): run stopped at t = {:.4f} s",
          st.f.norm(), suspicious_since_, fn_hat, settings_.stuck_force, settings_.stuck_time, st.t);
      events_.push_back({st.t, MonitorEventKind::Fault, msg});
      throw ControlFault(FaultKind::ForceSensorStuck, st.t, msg);
    }
  } else {
    suspicious_since_ = -1.0;
  }
}

}  // namespace dynreg::control
