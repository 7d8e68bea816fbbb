#include "control/signal_monitor.hpp"

#include <fmt/format.h>

namespace dynreg::control {

SignalMonitor::SignalMonitor(const Manipulator& arm, MonitorSettings settings, double contact_threshold)
    : arm_(arm), settings_(std::move(settings)), threshold_(contact_threshold) {}

void SignalMonitor::observe(const ControlStep& st) {
  if (!settings_.enabled) return;
  // The momentum observer on the controller's model π̂, with the command of the last period held
  // over it; f̂ = −(J_vᵀ)⁺ ρ is the force the arm exerts (the sensor's sign).
  if (!observer_) observer_.emplace(arm_.model(), VectorXd::Constant(arm_.dof(), settings_.observer_gain), TorqueSignal::held);
  observer_->update(st.t, st.q, st.qd, st.pi_hat);
  observer_->hold(st.tau);
  arm_.jacobian(st.q, J_);
  if (observer_->external_force(J_, f_ext_)) f_hat_ = -f_ext_;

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
