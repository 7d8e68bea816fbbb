// The momentum observer (runtime/control/momentum_observer.hpp) as the papers state it
// (De Luca & Mattone 2003; De Luca et al. 2006): r follows tau_ext as a first-order lag
// r' = K (tau_ext - r); with the exact model and no external torque r is only the quadrature
// error (second order in the step); F = (J^T)^+ r is the contact force the simulator applies.
// The logs here come from independent paths: the contact simulator (RK4 on B, C, g) and the
// generated inverse dynamics (tested against the oracle), never from the observer.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "case_study.hpp"
#include "control/contact_simulator.hpp"
#include "control/momentum_observer.hpp"
#include "puma560_rotors/puma560_rotors.h"
#include "robot_registry.hpp"

using namespace dynreg;
using namespace dynreg::control;

namespace {

struct Arm {
  Manipulator arm;
  VectorXd pi;     // the true parameters (payload included)
  VectorXd q0;
};
const Arm& arm_of(const std::string& robot) {
  static std::map<std::string, Arm> arms;
  auto it = arms.find(robot);
  if (it == arms.end()) {
    const casestudy::CaseStudyConfig cfg = casestudy::load_config(std::string(DYNREG_SOURCE_DIR) +
                                                                       "/runtime/casestudy/configs/" + robot + ".yaml");
    Manipulator a(casestudy::robot_model(cfg.robot));
    VectorXd pi = casestudy::case_parameters(a, cfg).pi_true, q0 = casestudy::initial_configuration(a, cfg);
    it = arms.emplace(robot, Arm{a, pi, q0}).first;
  }
  return it->second;
}

CompliantPlane plane_at(const Vector3d& x0, const Vector3d& n, double k) {
  CompliantPlane p;
  p.n = n;
  p.x0 = x0;
  p.k = k;
  return p;
}

// A joint PD with gravity compensation toward q_target (scaled by B: the Puma's wrist is light), the command held over each period Ts;
// the observer (exact model, held command) beside it. Returns the largest |r| (contact-free) or
// the largest |F_hat - f| after `settle` seconds (in contact), and the largest |f|.
struct Run {
  double worst_r = 0, worst_force_error = 0, force = 0, torque = 0;
};
Run closed_loop(const Arm& A, const CompliantPlane& plane, const VectorXd& q_target, double Ts, double duration,
                double K, double settle) {
  const Manipulator& arm = A.arm;
  const int n = arm.dof();
  ContactSimulator sim(arm, A.pi, plane, 4);
  sim.reset({A.q0, VectorXd::Zero(n)});
  MomentumObserver obs(arm.model(), VectorXd::Constant(n, K), TorqueSignal::held);
  VectorXd tau, F;
  MatrixXd J;
  Run run;
  for (int k = 0; k * Ts <= duration + 1e-12; ++k) {
    const double t = k * Ts;
    const VectorXd q = sim.state().q, qd = sim.state().qd;
    const VectorXd& r = obs.update(t, q, qd, A.pi);
    arm.jacobian(q, J);
    REQUIRE(obs.external_force(J, F));
    const Vector3d f = sim.contact_force();  // the force the arm exerts on the plane: F_ext = -f
    run.force = std::max(run.force, f.norm());
    if (t >= settle) {
      run.worst_r = std::max(run.worst_r, r.cwiseAbs().maxCoeff());
      run.worst_force_error = std::max(run.worst_force_error, (F + f).norm());
    }
    const VectorXd smooth = 0.5 * (1 - std::cos(M_PI * std::min(t / 0.5, 1.0))) * (q_target - A.q0) + A.q0;
    tau = arm.gravity(q, A.pi) + arm.mass_matrix(q, A.pi) * (100.0 * (smooth - q) - 20.0 * qd);
    run.torque = std::max(run.torque, tau.cwiseAbs().maxCoeff());
    obs.hold(tau);
    sim.advance(tau, Ts);
  }
  return run;
}

}  // namespace

TEST_CASE("momentum observer, exact model, no contact: r is the quadrature error, second order in the step",
          "[runtime][observer]") {
  for (const std::string robot : {"smart3", "puma560"}) {
    INFO(robot);
    const Arm& A = arm_of(robot);
    const CompliantPlane none = plane_at(Vector3d(50, 0, 0), Vector3d(1, 0, 0), 1e4);  // out of reach
    VectorXd target = A.q0 + VectorXd::Constant(A.arm.dof(), 0.4);
    const Run coarse = closed_loop(A, none, target, 0.002, 1.0, 50, 0), fine = closed_loop(A, none, target, 0.001, 1.0, 50, 0);
    UNSCOPED_INFO(robot << ": max |r| " << coarse.worst_r << " N m at 2 ms, " << fine.worst_r << " at 1 ms; max |tau| "
                        << coarse.torque);
    CHECK(coarse.force == 0);
    CHECK(coarse.worst_r < 1e-3 * coarse.torque);
    CHECK(coarse.worst_r / fine.worst_r > 3.0);  // 4 for a second-order error
  }
}

TEST_CASE("momentum observer in contact: (J^T)^+ r is the simulator's contact force after a few time constants",
          "[runtime][observer]") {
  for (const std::string robot : {"smart3", "puma560"}) {
    INFO(robot);
    const Arm& A = arm_of(robot);
    const Manipulator& arm = A.arm;
    // A plane 2 cm in front of the start position, normal along the first joint's approach; the
    // PD target lies 10 cm beyond it, so the arm presses on it and comes to rest.
    const Vector3d x0 = arm.position(A.q0);
    const Vector3d n = Vector3d(x0.x(), x0.y(), 0).normalized();
    const CompliantPlane plane = plane_at(x0 + 0.02 * n, n, 2e4);
    const VectorXd target = arm.inverse_kinematics(x0 + 0.12 * n, A.q0);
    const double K = 50;
    const Run run = closed_loop(A, plane, target, 0.001, 3.0, K, 2.0);
    UNSCOPED_INFO(robot << ": contact force up to " << run.force << " N; |F_hat - f| after 2 s <= " << run.worst_force_error << " N");
    REQUIRE(run.force > 20);
    CHECK(run.worst_force_error < 1e-5 * run.force);  // at rest: r has converged, the lag is gone
  }
}

TEST_CASE("momentum observer on a log of measured torques: friction included, a torque pulse followed as a first-order lag",
          "[runtime][observer]") {
  // Puma 560 with rotors and viscous + Coulomb friction; q(t) moves every joint one way (q̇ > 0,
  // no Coulomb reversal), tau = the generated inverse dynamics minus a known external torque
  // pulse on joint 2 from 0.6 s to 1.2 s (B q̈ + ... = tau + tau_ext).
  const RobotModel model = DYNREG_ROBOT_MODEL(puma560_rotors);
  const int n = model.dof;
  VectorXd theta(model.num_std), pi(model.num_base);
  model.nominal_standard_parameters(theta.data());
  for (int k = 0; k < model.num_std; ++k) {
    const int kind = model.standard_parameter_layout[k].kind;
    if (kind == DYNREG_THETA_VISCOUS) theta[k] = 1.5;
    if (kind == DYNREG_THETA_COULOMB) theta[k] = 3.0;
  }
  model.base_parameters(theta.data(), pi.data());
  const double K = 40, dt = 0.001, pulse = 25.0;
  MomentumObserver obs(model, VectorXd::Constant(n, K), TorqueSignal::sampled);
  double before = 0, worst_lag = 0, worst_after = 0;
  for (int k = 0; k * dt <= 2.0 + 1e-12; ++k) {
    const double t = k * dt;
    VectorXd q(n), qd(n), qdd(n), tau(n);
    for (int j = 0; j < n; ++j) {
      const double w = 1.0 + 0.3 * j;
      q[j] = 0.2 * j + 0.5 * t + 0.2 * std::sin(w * t);
      qd[j] = 0.5 + 0.2 * w * std::cos(w * t);
      qdd[j] = -0.2 * w * w * std::sin(w * t);
    }
    model.inverse_dynamics(q.data(), qd.data(), qdd.data(), pi.data(), tau.data());
    const bool on = t >= 0.6 && t < 1.2;
    if (on) tau[1] -= pulse;
    const VectorXd& r = obs.update(t, q, qd, tau, pi);
    if (t < 0.6) before = std::max(before, r.cwiseAbs().maxCoeff());
    // The lag of the continuous observer: r2 = pulse (1 - e^{-K (t - 0.6)}) while on, decaying after.
    const double expected = t < 0.6 ? 0 : on ? pulse * (1 - std::exp(-K * (t - 0.6)))
                                             : pulse * (1 - std::exp(-K * 0.6)) * std::exp(-K * (t - 1.2));
    worst_lag = std::max(worst_lag, std::abs(r[1] - expected));
    for (int j = 0; j < n; ++j)
      if (j != 1) worst_after = std::max(worst_after, std::abs(r[j]));
  }
  INFO("max |r| before the pulse " << before << " N m; joint 2 against the first-order lag " << worst_lag
                                   << " N m; other joints " << worst_after << " N m");
  CHECK(before < 1e-3);
  CHECK(worst_lag < 0.05 * pulse);  // the discrete lag: one step of K dt = 0.04 at the edges
  CHECK(worst_after < 0.01 * pulse);
}

TEST_CASE("momentum observer: bad gains, time not increasing and K dt > 1 are refused", "[runtime][observer]") {
  const Arm& A = arm_of("smart3");
  const RobotModel& m = A.arm.model();
  CHECK_THROWS_WITH(MomentumObserver(m, VectorXd::Constant(3, -1), TorqueSignal::held),
                    Catch::Contains("gain K1 = -1 is not a positive number"));
  CHECK_THROWS_AS(MomentumObserver(m, VectorXd::Constant(2, 1), TorqueSignal::held), std::invalid_argument);
  MomentumObserver obs(m, VectorXd::Constant(3, 100), TorqueSignal::sampled);
  const VectorXd z = VectorXd::Zero(3);
  obs.update(0.0, A.q0, z, z, A.pi);
  CHECK_THROWS_WITH(obs.update(0.0, A.q0, z, z, A.pi), Catch::Contains("time does not increase"));
  CHECK_THROWS_WITH(obs.update(0.02, A.q0, z, z, A.pi), Catch::Contains("K1 dt = 2 > 1"));
  VectorXd bad = z;
  bad[0] = NAN;
  CHECK_THROWS_WITH(obs.update(0.001, A.q0, bad, z, A.pi), Catch::Contains("non-finite input"));
  CHECK(obs.update(0.001, A.q0, z, z, A.pi).size() == 3);  // still usable
  // A held command goes through hold(), once per sample.
  CHECK_THROWS_AS(obs.update(0.002, A.q0, z, A.pi), std::invalid_argument);
  MomentumObserver held(m, VectorXd::Constant(3, 100), TorqueSignal::held);
  held.update(0.0, A.q0, z, A.pi);
  CHECK_THROWS_WITH(held.update(0.001, A.q0, z, A.pi), Catch::Contains("no command held"));
  held.hold(z);
  CHECK(held.update(0.001, A.q0, z, A.pi).size() == 3);
}
