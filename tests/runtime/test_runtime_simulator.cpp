// Sanity of the contact simulator (issue 4): holding τ = g(q) keeps the arm still; with τ = 0
// the total energy is conserved to integration accuracy, also through contacts with the
// compliant plane that are lost and regained (frictionless elastic contact is conservative).
#include <catch2/catch.hpp>

#include "case_study.hpp"
#include "control/contact_simulator.hpp"
#include "robot_registry.hpp"

using namespace dynreg;
using namespace dynreg::control;

namespace {
const Manipulator& arm() {
  static const Manipulator a(casestudy::robot_model("smart3"));
  return a;
}
VectorXd pi_true() {
  static const VectorXd pi = casestudy::case_parameters(arm(), casestudy::default_config()).pi_true;
  return pi;
}
CompliantPlane far_plane() {
  CompliantPlane p;
  p.n = Vector3d(1, 0, 0);
  p.x0 = Vector3d(5.0, 0, 0);  // out of reach
  p.k = 1e5;
  return p;
}
VectorXd q_start() {
  VectorXd q(3);
  q << 0.3, -0.9, 1.7;
  return q;
}

// Energy drift of a τ = 0 run of `duration` with `substeps` RK4 steps per 2 ms, and the number
// of contact episodes seen at the 2 ms samples.
struct Drift {
  double max_error = 0, energy_scale = 0;
  int contacts = 0;
};
Drift free_motion(const CompliantPlane& plane, int substeps, double duration) {
  ContactSimulator sim(arm(), pi_true(), plane, substeps);
  VectorXd qd(3);
  qd << 0.8, -0.5, 1.2;
  sim.reset({q_start(), qd});
  const double E0 = sim.energy();
  Drift d;
  bool in = false;
  const VectorXd zero = VectorXd::Zero(3);
  for (int k = 0; k < int(duration / 0.002); ++k) {
    sim.advance(zero, 0.002);
    d.max_error = std::max(d.max_error, std::abs(sim.energy() - E0));
    d.energy_scale = std::max(d.energy_scale, arm().kinetic_energy(sim.state().q, sim.state().qd, pi_true()));
    const bool now = sim.contact_force().norm() > 0;
    if (now && !in) ++d.contacts;
    in = now;
  }
  return d;
}
}  // namespace

TEST_CASE("holding tau = g(q) with no contact keeps the arm still", "[runtime][simulator]") {
  ContactSimulator sim(arm(), pi_true(), far_plane(), 8);
  sim.reset({q_start(), VectorXd::Zero(3)});
  const VectorXd tau = arm().gravity(q_start(), pi_true());
  for (int k = 0; k < 500; ++k) sim.advance(arm().gravity(sim.state().q, pi_true()), 0.002);  // 1 s
  CHECK((sim.state().q - q_start()).norm() < 1e-12);
  CHECK(sim.state().qd.norm() < 1e-12);
  // Without the gravity torque the arm does fall (the test above is not vacuous).
  sim.reset({q_start(), VectorXd::Zero(3)});
  for (int k = 0; k < 50; ++k) sim.advance(0.9 * tau, 0.002);
  CHECK((sim.state().q - q_start()).norm() > 1e-3);
}

TEST_CASE("with tau = 0 the total energy is conserved to integration accuracy", "[runtime][simulator]") {
  const Drift coarse = free_motion(far_plane(), 2, 2.0), fine = free_motion(far_plane(), 4, 2.0);
  INFO("drift " << coarse.max_error << " J (2 substeps), " << fine.max_error << " J (4), kinetic scale " << coarse.energy_scale);
  CHECK(coarse.energy_scale > 10.0);  // the arm really swings
  CHECK(fine.max_error < 1e-6 * fine.energy_scale);
  // RK4: the drift shrinks roughly 16x when the step is halved; at least 8x.
  CHECK(fine.max_error < coarse.max_error / 8.0);
}

TEST_CASE("energy is conserved through contacts that are lost and regained", "[runtime][simulator][contact]") {
  // A floor just below the swinging end effector: n points into the environment (down).
  ContactSimulator probe(arm(), pi_true(), far_plane(), 8);
  const double z0 = arm().position(q_start()).z();
  CompliantPlane floor;
  floor.n = Vector3d(0, 0, -1);
  floor.x0 = Vector3d(0, 0, z0 - 0.05);
  floor.k = 1e5;
  const Drift d = free_motion(floor, 8, 2.0), d2 = free_motion(floor, 16, 2.0);
  INFO("contacts " << d.contacts << ", drift " << d.max_error << " J (8 substeps), " << d2.max_error << " J (16)");
  CHECK(d.contacts >= 2);           // contact lost and regained
  CHECK(d.contacts == d2.contacts);
  CHECK(d2.max_error < 1e-4 * d2.energy_scale);
  CHECK(d2.max_error < d.max_error);  // an integration error: it shrinks with the step
}

TEST_CASE("simulator rejects bad input", "[runtime][simulator]") {
  CHECK_THROWS_AS(ContactSimulator(arm(), pi_true(), far_plane(), 0), std::invalid_argument);
  ContactSimulator sim(arm(), pi_true(), far_plane(), 2);
  sim.reset({q_start(), VectorXd::Zero(3)});
  VectorXd tau = VectorXd::Zero(3);
  tau(1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(sim.advance(tau, 0.002), std::runtime_error);
}
