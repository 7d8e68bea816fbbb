#include "control/closed_loop.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace dynreg::control {

RunResult run_closed_loop(ForcePositionController& ctrl, ContactSimulator& sim, const ClosedLoopSettings& cfg) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Manipulator& arm = ctrl.arm();
  const double Ts = ctrl.settings().Ts;
  const double t0 = sim.time();
  const long steps = std::lround(std::floor((cfg.t_final - t0) / Ts + 1e-9));
  SignalMonitor monitor(arm, cfg.monitor, ctrl.settings().contact_threshold);
  RunResult res;
  res.samples.reserve(size_t(steps + 1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  long next_progress = 0;
  const ObservedForce& of = cfg.observed_force;
  std::optional<MomentumObserver> observer;
  if (of.enabled) observer.emplace(arm.model(), VectorXd::Constant(arm.dof(), of.gain), TorqueSignal::held);
  VectorXd F;
  MatrixXd J;

  auto stop = [&](RunStatus status, std::optional<FaultKind> kind, const std::string& msg, double t) {
    res.status = status;
    res.fault = kind;
    res.message = msg;
    monitor.add_event({t, MonitorEventKind::Fault, msg});
  };

  for (long k = 0; k <= steps; ++k) {
    const double t = t0 + k * Ts;
    if (cfg.progress && k >= next_progress) {
      cfg.progress(t, cfg.t_final);
      next_progress += std::max(1L, steps / 10);
    }
    // Sampling (with the injected sensor faults).
    VectorXd q = sim.state().q, qd = sim.state().qd;
    const Vector3d f_true = sim.contact_force();
    Vector3d f = f_true;
    if (cfg.faults.force_stuck_zero_from && t >= *cfg.faults.force_stuck_zero_from - 1e-12) f.setZero();
    if (cfg.faults.non_finite_from && t >= *cfg.faults.non_finite_from - 1e-12) {
      switch (cfg.faults.non_finite_signal) {
        case MeasuredSignal::q: q(0) = nan; break;
        case MeasuredSignal::qd: qd(0) = nan; break;
        case MeasuredSignal::f: f(0) = nan; break;
      }
    }
    try {
      if (observer) {  // case (e): no force sensor
        observer->update(t, q, qd, of.pi.size() ? of.pi : ctrl.pi_hat());
        ctrl.frame().jacobian(q, J);
        if (!observer->external_force(J, F))
          throw ControlFault(FaultKind::SingularJacobian, t, fmt::format("t = {:.4f} s: J J^T of the force estimate is singular", t));
        f = -F.head<3>();
      }
      const ControlStep& st = ctrl.step(t, q, qd, f);
      monitor.observe(st);
      if (observer) observer->hold(st.tau);
      Sample s{st, f_true, lyapunov(ctrl.frame(), st, ctrl.settings().gains, sim.plane_at(t), sim.pi_true()),
               (st.pi_hat - sim.pi_true()).norm(), observer ? f : monitor.force_estimate()};
      res.samples.push_back(std::move(s));
      res.t_end = t;
      if (k == steps) break;
      sim.advance(st.tau, Ts);
    } catch (const ControlFault& e) {
      stop(RunStatus::Fault, e.kind(), e.what(), t);
      break;
    } catch (const std::runtime_error& e) {
      stop(RunStatus::SimulationFailure, std::nullopt, fmt::format("simulation failed at t = {:.4f} s: {}", t, e.what()), t);
      break;
    }
  }
  res.events = monitor.events();
  if (cfg.progress && res.status == RunStatus::Completed) cfg.progress(res.t_end, cfg.t_final);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace dynreg::control
