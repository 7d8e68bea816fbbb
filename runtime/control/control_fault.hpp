#pragma once
// Faults that stop a closed-loop run with a clear status instead of letting NaN or garbage
// propagate (issue 7): a near-singular Jacobian before J⁻¹ is formed (eqs. (34)–(35)), a
// non-finite measured signal, an implausible force sensor.
#include <stdexcept>
#include <string>

namespace dynreg::control {

enum class FaultKind {
  SingularJacobian,   // cond(J) above the configured bound: J⁻¹ of eqs. (34)–(35) not formed
  NonFiniteSignal,    // NaN or Inf in q, q̇ or f as measured, or in a computed torque
  ForceSensorStuck,   // sensor reads no force while the dynamics show a contact force
};

inline const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::SingularJacobian: return "singular_jacobian";
    case FaultKind::NonFiniteSignal: return "non_finite_signal";
    case FaultKind::ForceSensorStuck: return "force_sensor_stuck";
  }
  return "unknown";
}

class ControlFault : public std::runtime_error {
 public:
  ControlFault(FaultKind kind, double t, const std::string& what)
      : std::runtime_error(what), kind_(kind), t_(t) {}
  FaultKind kind() const { return kind_; }
  double time() const { return t_; }

 private:
  FaultKind kind_;
  double t_;
};

}  // namespace dynreg::control
