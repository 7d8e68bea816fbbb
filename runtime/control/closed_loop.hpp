#pragma once
// A closed-loop run: every T_s the controller samples q, q̇ (joint sensors) and f (force
// sensor, or the momentum observer's estimate: ObservedForce) from the simulator, computes τ (eq. (33)) and the simulator integrates the arm over
// the period with τ held. Sensor faults can be injected to exercise the fault handling.
// A ControlFault or a simulator failure ends the run with a clear status; the samples up to
// the fault are kept.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/contact_simulator.hpp"
#include "control/force_position_controller.hpp"
#include "control/lyapunov.hpp"
#include "control/momentum_observer.hpp"
#include "control/signal_monitor.hpp"

namespace dynreg::control {

enum class MeasuredSignal { q, qd, f };
inline const char* to_string(MeasuredSignal s) { return s == MeasuredSignal::q ? "q" : s == MeasuredSignal::qd ? "qd" : "f"; }

// Sensor faults injected between the simulator and the controller (tests of issue 7).
struct SensorFaults {
  std::optional<double> non_finite_from;        // from this time one signal reads NaN
  MeasuredSignal non_finite_signal = MeasuredSignal::f;
  std::optional<double> force_stuck_zero_from;  // from this time the force sensor reads 0
};

struct Sample {
  ControlStep step;          // what the controller sampled and computed
  Vector3d f_true;           // the plane's force at the sample (equals step.f without faults)
  LyapunovTerms lyapunov;    // V of eq. (31)
  double param_error_norm;   // ‖π̂ − π‖ (π = π_true)
  Vector3d f_observer;       // the momentum observer's f̂ (the monitor's; the controller's f in case (e))
};

enum class RunStatus { Completed, Fault, SimulationFailure };
inline const char* to_string(RunStatus s) {
  return s == RunStatus::Completed ? "completed" : s == RunStatus::Fault ? "fault" : "simulation_failure";
}

struct RunResult {
  std::vector<Sample> samples;
  std::vector<MonitorEvent> events;   // contact sensed / lost / regained, faults
  RunStatus status = RunStatus::Completed;
  std::optional<FaultKind> fault;
  std::string message;                // empty when completed
  double wall_time_s = 0;
  double t_end = 0;                   // last sample time
};

// Sensorless contact (case (e)): the controller's f is the momentum observer's estimate
// f̂ = −F̂, F̂ = (Jᵀ)⁺ r with the controller's task Jacobian J (m = 3 or 6, the force part),
// instead of the force sensor's reading; the command of each period is held over it.
struct ObservedForce {
  bool enabled = false;
  double gain = kUnset;  // K [1/s], every joint
  VectorXd pi;           // the observer's model (e.g. identified, payload included); empty: the controller's π̂
};

struct ClosedLoopSettings {
  double t_final = 3.0;
  SensorFaults faults;
  MonitorSettings monitor;
  ObservedForce observed_force;
  // Called now and then with (t, t_final) for progress reports; may be empty.
  std::function<void(double, double)> progress;
};

// Runs from the simulator's current state until t_final. The controller's sampling time is T_s.
RunResult run_closed_loop(ForcePositionController& controller, ContactSimulator& sim, const ClosedLoopSettings& settings);

}  // namespace dynreg::control
