#pragma once
// Supervision of the measured signals during a run (issue 7).
// - Contact state from the force sensor: first contact, contact lost, contact regained. Losing
//   contact is reported and the run CONTINUES unchanged (f_d is kept, the force-error integral
//   keeps acting and drives the end effector back onto the surface), which is what the
//   controller of eqs. (33)–(36) does; the paper assumes contact is not lost (section 3).
// - Force sensor stuck at zero: a zero reading is told apart from a real loss of contact by a
//   generalized-momentum observer (momentum_observer.hpp, the command held over each period)
//   built on the controller's model π̂: its residual ρ → −J_vᵀ f, f̂ = −(J_vᵀ)⁺ ρ (least squares for n > 3). After contact has once been sensed, a reading ‖f‖ ≤ threshold while
//   n̂ᵀf̂ > stuck_force for stuck_time stops the run: ControlFault(ForceSensorStuck).
//   With a stuck sensor the force-error integral winds up and the true force ramps up fast
//   (order 10³ N/s with the paper's gains), so the threshold is crossed within tens of ms; a
//   real loss of contact leaves only the observer's decay and the model error (payload
//   inertia in cases (b), (c)) along n̂, which stay below it.
#include <optional>
#include <string>
#include <vector>

#include "control/force_position_controller.hpp"
#include "control/momentum_observer.hpp"

namespace dynreg::control {

// No defaults here (runtime/casestudy/case_config.hpp holds them).
struct MonitorSettings {
  bool enabled = false;
  Vector3d normal = Vector3d::Constant(kUnset);  // n̂: orientation of the surface, known in the paper
  double observer_gain = kUnset;                 // K_O [1/s]
  double stuck_force = kUnset;                   // [N] along n̂
  double stuck_time = kUnset;                    // [s]
};

enum class MonitorEventKind { ContactSensed, ContactLost, ContactRegained, Fault };
inline const char* to_string(MonitorEventKind k) {
  switch (k) {
    case MonitorEventKind::ContactSensed: return "contact_sensed";
    case MonitorEventKind::ContactLost: return "contact_lost";
    case MonitorEventKind::ContactRegained: return "contact_regained";
    case MonitorEventKind::Fault: return "fault";
  }
  return "unknown";
}

struct MonitorEvent {
  double t;
  MonitorEventKind kind;
  std::string message;
};

class SignalMonitor {
 public:
  SignalMonitor(const Manipulator& arm, MonitorSettings settings, double contact_threshold);

  // After each controller step (its samples, τ and π̂). Throws ControlFault(ForceSensorStuck).
  void observe(const ControlStep& step);

  const std::vector<MonitorEvent>& events() const { return events_; }
  void add_event(MonitorEvent e) { events_.push_back(std::move(e)); }
  const Vector3d& force_estimate() const { return f_hat_; }  // f̂ from the observer
  bool in_contact() const { return in_contact_; }
  int contact_losses() const { return losses_; }

 private:
  const Manipulator& arm_;
  MonitorSettings settings_;
  double threshold_;
  bool started_ = false, ever_contact_ = false, in_contact_ = false;
  int losses_ = 0;
  double suspicious_since_ = -1.0;
  std::optional<MomentumObserver> observer_;
  VectorXd f_ext_;
  MatrixXd J_;
  Vector3d f_hat_ = Vector3d::Zero();
  std::vector<MonitorEvent> events_;
};

}  // namespace dynreg::control
