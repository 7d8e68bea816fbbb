// Components of the runtime, each against independent evidence (closed forms, numerical
// integration or differentiation, physics of a point mass).
#include <catch2/catch.hpp>
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>

#include "case_study.hpp"
#include "control/force_position_controller.hpp"
#include "control/reference_velocity.hpp"
#include "control/rigid_body.hpp"
#include "control/segment_chain.hpp"
#include "robot_registry.hpp"
#include "control/task_space.hpp"

using namespace dynreg;
using namespace dynreg::control;
using Catch::Matchers::Contains;

namespace {
const Manipulator& arm() {
  static const Manipulator a(casestudy::robot_model("smart3"));
  return a;
}
VectorXd random_q(std::mt19937& g, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorXd q(3);
  for (int i = 0; i < 3; ++i) q(i) = u(g);
  return q;
}
// J(q) numerically differentiated along q̇: an independent J̇.
MatrixXd numeric_Jdot(const VectorXd& q, const VectorXd& qd) {
  const double h = 1e-6;
  return (arm().jacobian(q + h * qd) - arm().jacobian(q - h * qd)) / (2 * h);
}
VectorXd q_elbow_up() { return arm().inverse_kinematics(Vector3d(0.95, 0.0, 0.02), (VectorXd(3) << 0, -1, 1.8).finished()); }
}  // namespace

TEST_CASE("rigid_body_parameters matches a numerically integrated solid cylinder", "[runtime][payload]") {
  // The paper's payload: 12 kg, central moments 0.0475, 0.0475, 0.015 kg m² = a solid cylinder of
  // radius 0.05 m and length 0.2 m (m r²/2 = 0.015, m(3r² + h²)/12 = 0.0475).
  const double m = 12.0, R = 0.05, H = 0.2;
  const Vector3d c(0.8, -0.03, 0.05);  // an off-axis position exercises the products of inertia
  // Midpoint-rule integration of ∫(|r|²1 − r rᵀ) dm and ∫r dm over the cylinder (axis z).
  const int nr = 60, nphi = 120, nz = 60;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  Vector3d first = Vector3d::Zero();
  double mass = 0;
  const double rho = m / (M_PI * R * R * H);
  for (int i = 0; i < nr; ++i) {
    const double r = (i + 0.5) * R / nr;
    for (int j = 0; j < nphi; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / nphi;
      for (int k = 0; k < nz; ++k) {
        const double z = -H / 2 + (k + 0.5) * H / nz;
        const double dm = rho * r * (R / nr) * (2 * M_PI / nphi) * (H / nz);
        const Vector3d p = c + Vector3d(r * std::cos(phi), r * std::sin(phi), z);
        I += dm * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
        first += dm * p;
        mass += dm;
      }
    }
  }
  const StandardParameters P = rigid_body_parameters(m, c, diagonal_inertia(0.0475, 0.0475, 0.015));
  CHECK(mass == Approx(m).epsilon(1e-12));
  CHECK(P(0) == Approx(m));
  for (int i = 0; i < 3; ++i) CHECK(P(1 + i) == Approx(first(i)).epsilon(1e-9));
  // Layout m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz with tensor elements (Ixy = −∫xy dm).
  const double expect[6] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
  for (int i = 0; i < 6; ++i) CHECK(P(4 + i) == Approx(expect[i]).epsilon(1e-3).margin(1e-6));  // grid error ~1e-4
  CHECK(P(5) > 0.0);  // x > 0, y < 0 at the centre: −∫xy dm > 0
}

TEST_CASE("rigid_body_parameters rejects non-physical bodies", "[runtime][payload]") {
  CHECK_THROWS_AS(rigid_body_parameters(-1.0, Vector3d::Zero(), diagonal_inertia(1, 1, 1)), std::invalid_argument);
  CHECK_THROWS_WITH(rigid_body_parameters(1.0, Vector3d::Zero(), diagonal_inertia(0.1, 0.1, 0.3)),
                    Contains("triangle inequality"));
  CHECK_THROWS_AS(add_to_link(VectorXd::Zero(33), 4, StandardParameters::Zero()), std::invalid_argument);
}

TEST_CASE("the case-study payload is a 12 kg body at the task point", "[runtime][payload]") {
  // Physics of a load at x(q): its gravity torque is Jᵀ(0, 0, m g) and its inertia m JᵀJ plus a
  // positive semidefinite rotational part bounded by its largest central moment.
  const auto cfg = casestudy::default_config();
  const auto P = casestudy::case_parameters(arm(), cfg);
  std::mt19937 g(7);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = random_q(g, 3.0);
    const MatrixXd J = arm().jacobian(q);
    const VectorXd dg = arm().gravity(q, P.pi_true) - arm().gravity(q, P.pi_nominal);
    CHECK((dg - J.transpose() * Vector3d(0, 0, 12.0 * 9.81)).norm() < 1e-9);
    const MatrixXd dB = arm().mass_matrix(q, P.pi_true) - arm().mass_matrix(q, P.pi_nominal) - 12.0 * J.transpose() * J;
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (dB + dB.transpose())).eigenvalues();
    CHECK(eig.minCoeff() > -1e-9);
    CHECK(eig.maxCoeff() < 3 * 0.0475 + 1e-9);  // |ω|² ≤ 3 q̇ᵀq̇ for this arm's axes
  }
  // And U difference is m g Δz, from the line integral of g.
  const VectorXd q0 = q_elbow_up(), q1 = q0 + Vector3d(0.3, -0.4, 0.5);
  const double dU = arm().potential_energy(q1, P.pi_true, q0) - arm().potential_energy(q1, P.pi_nominal, q0);
  CHECK(dU == Approx(12.0 * 9.81 * (arm().position(q1).z() - arm().position(q0).z())).epsilon(1e-10));
}

TEST_CASE("the generated model is consistent through the runtime's view", "[runtime][model]") {
  std::mt19937 g(11);
  const VectorXd pi = arm().base_parameters(arm().nominal_standard_parameters());
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = random_q(g, 3.0), qd = random_q(g), s = random_q(g), sd = random_q(g);
    const VectorXd lhs = arm().regressor(q, qd, s, sd) * pi;
    const VectorXd rhs = arm().mass_matrix(q, pi) * sd + arm().coriolis_matrix(q, qd, pi) * s + arm().gravity(q, pi);
    CHECK((lhs - rhs).norm() < 1e-9 * (1 + rhs.norm()));
    CHECK((arm().jacobian_dot(q, qd) - numeric_Jdot(q, qd)).norm() < 1e-7);
    // ẋ = J q̇ against a numerical derivative of position().
    const double h = 1e-6;
    const Vector3d xd = (arm().position(q + h * qd) - arm().position(q - h * qd)) / (2 * h);
    CHECK((arm().jacobian(q) * qd - xd).norm() < 1e-8);
  }
  const VectorXd q0 = q_elbow_up();
  CHECK((arm().position(q0) - Vector3d(0.95, 0.0, 0.02)).norm() < 1e-12);
  CHECK(q0(1) < 0.0);  // elbow up
}

TEST_CASE("compliant plane: f = k n nᵀ(x − x0) inside, zero outside", "[runtime][plane]") {
  CompliantPlane p;
  p.n = Vector3d(1, 0, 0);
  p.x0 = Vector3d(0.97, 0, 0);
  p.k = 1e5;
  CHECK(p.force(Vector3d(0.96, 0.1, 0.3)).norm() == 0.0);
  CHECK(p.force(Vector3d(0.97, 0, 0)).norm() == 0.0);
  const Vector3d f = p.force(Vector3d(0.9703, 0.2, -0.1));
  CHECK(f.x() == Approx(30.0));
  CHECK(f.y() == 0.0);
  CHECK(f.z() == 0.0);
  CHECK(p.elastic_energy(Vector3d(0.9703, 0, 0)) == Approx(0.5 * 30.0 * 0.0003));
  p.n = Vector3d(1, 1, 0);
  CHECK_THROWS_AS(p.validate(), std::invalid_argument);
}

TEST_CASE("trapezoidal segment: the paper's approach (trapezoid) and slide (triangle)", "[runtime][trajectory]") {
  const auto approach = TrapezoidalSegment::from_duration(Vector3d(0.9, 0, 0), Vector3d(1.0, 0, 0), 1.5, 0.12);
  CHECK_FALSE(approach.triangular());
  CHECK(approach.accel_time() == Approx(1.5 - 0.1 / 0.12));  // t_a = T − L/v = 2/3 s
  CHECK(approach.peak_velocity() == Approx(0.12));
  CHECK(approach.acceleration() == Approx(0.12 / (2.0 / 3.0)));
  CHECK((approach.at(1.5).x - Vector3d(1.0, 0, 0)).norm() < 1e-15);
  CHECK((approach.at(2.0).x - Vector3d(1.0, 0, 0)).norm() < 1e-15);
  CHECK(approach.at(0.75).v.x() == Approx(0.12));

  const auto slide = TrapezoidalSegment::from_duration(Vector3d(1, 0, 0), Vector3d(1, 0, 0.03), 0.6, 0.1);
  CHECK(slide.triangular());  // 0.1 m/s = 2L/T exactly: no cruise phase
  CHECK(slide.accel_time() == Approx(0.3));
  CHECK(slide.peak_velocity() == Approx(0.1));
  CHECK(slide.at(0.3).v.z() == Approx(0.1));
  CHECK(slide.at(0.6).x.z() == Approx(0.03));

  // Derivatives agree with finite differences of the position, and the path is continuous at
  // the phase boundaries, for both shapes.
  for (const auto* seg : {&approach, &slide}) {
    const double T = seg->duration(), h = 1e-6;
    for (double t = 0.001; t < T; t += T / 97.0) {
      CHECK((seg->s(t + h) - seg->s(t - h)) / (2 * h) == Approx(seg->sd(t)).margin(1e-7));
      CHECK((seg->sd(t + h) - seg->sd(t - h)) / (2 * h) == Approx(seg->sdd(t)).margin(1e-6));
    }
    for (double tb : {seg->accel_time(), T - seg->accel_time()}) {
      CHECK(seg->s(tb - 1e-9) == Approx(seg->s(tb + 1e-9)).margin(1e-12));
      CHECK(seg->sd(tb - 1e-9) == Approx(seg->sd(tb + 1e-9)).margin(1e-8));
    }
  }
  // v_max above 2L/T is a bound: triangular at 2L/T. v_max ≤ L/T is impossible.
  const auto loose = TrapezoidalSegment::from_duration(Vector3d::Zero(), Vector3d(0.1, 0, 0), 1.0, 1.0);
  CHECK(loose.triangular());
  CHECK(loose.peak_velocity() == Approx(0.2));
  CHECK_THROWS_AS(TrapezoidalSegment::from_duration(Vector3d::Zero(), Vector3d(0.1, 0, 0), 1.0, 0.1), std::invalid_argument);
}

TEST_CASE("trapezoidal segment from velocity and acceleration limits, triangular when short", "[runtime][trajectory]") {
  const auto longer = TrapezoidalSegment::from_limits(Vector3d::Zero(), Vector3d(0, 0, 0.5), 0.1, 0.5);
  CHECK_FALSE(longer.triangular());
  CHECK(longer.duration() == Approx(0.5 / 0.1 + 0.1 / 0.5));
  const auto shorter = TrapezoidalSegment::from_limits(Vector3d::Zero(), Vector3d(0, 0, 0.01), 0.1, 0.5);
  CHECK(shorter.triangular());
  CHECK(shorter.peak_velocity() == Approx(std::sqrt(0.01 * 0.5)));
  CHECK(shorter.peak_velocity() < 0.1);
  CHECK(shorter.duration() == Approx(2 * std::sqrt(0.01 / 0.5)));
  CHECK(shorter.at(shorter.duration()).x.z() == Approx(0.01));
}

TEST_CASE("segment chain: both readings of the 0.4 s lapse", "[runtime][trajectory]") {
  SegmentChain after_end(Vector3d(0.9, 0, 0));
  after_end.append_from_duration(Vector3d(1, 0, 0), 1.5, 0.12, SegmentStart::AfterPrevious, 0.0);
  after_end.append_from_duration(Vector3d(1, 0, 0.03), 0.6, 0.1, SegmentStart::AfterPrevious, 0.4);
  CHECK(*after_end.start_time(1, std::nullopt) == Approx(1.9));
  CHECK(*after_end.end_time(1, std::nullopt) == Approx(2.5));
  CHECK((after_end.at(1.7).x - Vector3d(1, 0, 0)).norm() < 1e-15);
  CHECK((after_end.at(3.0).x - Vector3d(1, 0, 0.03)).norm() < 1e-15);

  SegmentChain after_switch(Vector3d(0.9, 0, 0));
  after_switch.append_from_duration(Vector3d(1, 0, 0), 1.5, 0.12, SegmentStart::AfterPrevious, 0.0);
  after_switch.append_from_duration(Vector3d(1, 0, 0.03), 0.6, 0.1, SegmentStart::AfterForceSwitch, 0.4);
  CHECK_FALSE(after_switch.start_time(1, std::nullopt));
  CHECK(after_switch.at(2.0).x.z() == 0.0);  // pending: no slide before the switch
  const double ts = 0.924;                   // the slide then overlaps the approach's end
  CHECK(*after_switch.start_time(1, ts) == Approx(1.324));
  // x_d stays continuous (no jump larger than v_max·dt) across the overlap.
  double worst = 0;
  for (double t = 0; t < 3.0; t += 1e-4) worst = std::max(worst, (after_switch.at(t + 1e-4, ts).x - after_switch.at(t, ts).x).norm());
  CHECK(worst < (0.12 + 0.1) * 1e-4 * 1.0001);
  CHECK((after_switch.at(3.0, ts).x - Vector3d(1, 0, 0.03)).norm() < 1e-15);
}

TEST_CASE("gains violating lambda1^2 > 2 lambda2 k_hat are rejected", "[runtime][gains]") {
  ControlGains g = casestudy::CaseStudyConfig{}.gains;  // the paper's: 200² = 40000 > 2·0.15·1e5 = 30000
  CHECK_NOTHROW(validate(g, 16));
  CHECK(stability_margin(g) == Approx(10000.0));
  g.lambda2 = 0.25;  // 2·0.25·1e5 = 50000 > 40000
  CHECK_THROWS_AS(validate(g, 16), GainError);
  CHECK_THROWS_WITH(validate(g, 16), Contains("lambda1^2 > 2*lambda2*k_hat") && Contains("allow_unstable_gains"));
  g.lambda2 = 0.2;  // the boundary 40000 = 40000 is not strictly stable either
  CHECK_THROWS_AS(validate(g, 16), GainError);
  g.allow_unstable = true;
  CHECK_NOTHROW(validate(g, 16));
  ControlGains a = casestudy::CaseStudyConfig{}.gains;
  a.adaptation = Adaptation::On;
  a.Gamma = MatrixXd::Identity(16, 16);
  CHECK_NOTHROW(validate(a, 16));
  a.Gamma(3, 3) = -1.0;
  CHECK_THROWS_WITH(validate(a, 16), Contains("positive definite"));
  a.Gamma = MatrixXd::Identity(15, 15);
  CHECK_THROWS_AS(validate(a, 16), GainError);
  ControlGains z = casestudy::CaseStudyConfig{}.gains;
  z.kD = 0.0;
  CHECK_THROWS_AS(validate(z, 16), GainError);
}

TEST_CASE("a configuration with unstable gains is rejected by the case-study runner", "[runtime][gains]") {
  auto cfg = casestudy::default_config();
  cfg.gains.k_hat = 2e5;  // 2·0.15·2e5 = 60000 > 40000
  CHECK_THROWS_AS(casestudy::run_case(arm(), cfg, 'a'), GainError);
  cfg.gains.allow_unstable = true;
  cfg.duration = 0.05;
  CHECK(casestudy::run_case(arm(), cfg, 'a').run.status == RunStatus::Completed);
}

TEST_CASE("configs/smart3.yaml is the built-in default; bad files are rejected with file, line and key", "[runtime][config]") {
  const auto def = casestudy::default_config();
  const auto cfg = casestudy::load_config(DYNREG_SOURCE_DIR "/runtime/casestudy/configs/smart3.yaml");
  CHECK(cfg.Ts == def.Ts);
  CHECK(cfg.duration == def.duration);
  CHECK(cfg.substeps == def.substeps);
  CHECK(cfg.max_condition == def.max_condition);
  CHECK(cfg.gains.lambda1 == def.gains.lambda1);
  CHECK(cfg.gains.lambda2 == def.gains.lambda2);
  CHECK(cfg.gains.kD == def.gains.kD);
  CHECK(cfg.gains.k_hat == def.gains.k_hat);
  CHECK((cfg.gamma_diagonal - def.gamma_diagonal).norm() < 1e-15);
  CHECK(cfg.plane.x0 == def.plane.x0);
  CHECK(cfg.plane.k == def.plane.k);
  CHECK(cfg.f_commanded == def.f_commanded);
  CHECK(cfg.payload.com == def.payload.com);
  CHECK(cfg.payload.central_moments == def.payload.central_moments);
  CHECK(cfg.trajectory.lapse_from == def.trajectory.lapse_from);
  CHECK(cfg.q_branch == def.q_branch);

  const std::string bad = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/dynreg_bad_config.yaml";
  {
    std::ofstream(bad) << "gains: {lambda1: 200, lamda2: 0.1}\n";
  }
  CHECK_THROWS_WITH(casestudy::load_config(bad), Contains("gains.lamda2") && Contains("unknown key"));
  CHECK_THROWS_WITH(casestudy::load_config(bad), Contains(bad + ":1:"));
  {
    std::ofstream(bad) << "gains: {lambda1: fast}\n";
  }
  CHECK_THROWS_WITH(casestudy::load_config(bad), Contains("gains.lambda1"));
  std::remove(bad.c_str());
}

TEST_CASE("configuration keys are checked by the same core as the robot files: near misses named, duplicates refused",
          "[runtime][config]") {
  using Catch::Matchers::Equals;
  CHECK_THROWS_WITH(casestudy::load_config_text("gains: {lambda1: 200, lamda2: 0.1}\n", "c.yaml"),
                    Equals("c.yaml:1:23: gains.lamda2: unknown key (did you mean 'lambda2'?)"));
  CHECK_THROWS_WITH(casestudy::load_config_text("gains: {lambda1: 200, lambda1: 100}\n", "c.yaml"),
                    Equals("c.yaml:1:23: gains.lambda1: duplicate key"));
  CHECK_THROWS_WITH(casestudy::load_config_text("gains: {lambda1: 200, [1]: 100}\n", "c.yaml"),
                    Equals("c.yaml:1:23: gains: keys must be plain names"));
  CHECK_THROWS_WITH(casestudy::load_config_text("frobnicate: 1\n", "c.yaml"), Equals("c.yaml:1:1: frobnicate: unknown key"));
}

TEST_CASE("force set point: zero until a contact force is sensed, then kept", "[runtime][setpoint]") {
  ForceSetpoint sp(Vector3d(30, 0, 0), 0.0);
  CHECK(sp.update(0.0, Vector3d::Zero()).norm() == 0.0);
  CHECK_FALSE(sp.switch_time());
  CHECK(sp.update(0.5, Vector3d(1e-9, 0, 0)).x() == 30.0);
  CHECK(*sp.switch_time() == 0.5);
  CHECK(sp.update(0.6, Vector3d::Zero()).x() == 30.0);  // contact lost: set point kept
  CHECK(*sp.switch_time() == 0.5);
}

TEST_CASE("reference velocity sigma, sigma-dot of eqs. (34)-(35)", "[runtime][reference]") {
  std::mt19937 g(5);
  const VectorXd q = q_elbow_up();
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd qd = random_q(g);
    TaskReference ref{Vector3d(random_q(g)), Vector3d(random_q(g))};
    const MatrixXd J = arm().jacobian(q);
    const JointReference jr = joint_reference(arm(), q, qd, J, ref, 100.0, 0.0);
    CHECK((J * jr.sigma - ref.r).norm() < 1e-12);
    // ṙ = d/dt(J σ) = J σ̇ + J̇ σ, with J̇ from finite differences.
    CHECK((J * jr.sigmad + numeric_Jdot(q, qd) * jr.sigma - ref.rd).norm() < 1e-7);
  }
  // eqs. (11)-(12) by hand.
  DesiredMotion d;
  d.x = Vector3d(1, 0, 0);
  d.v = Vector3d(0, 0, 0.1);
  d.a = Vector3d(0, 0, 0.2);
  const auto tr = task_reference(d, Vector3d(0.99, 0, 0.01), Vector3d(0.1, 0, 0), Vector3d(20, 0, 0), Vector3d(30, 0, 0),
                                 Vector3d(-2, 0, 0), 200, 0.15);
  CHECK(tr.r.x() == Approx(0 - 200 * (-0.01) - 0.15 * (-2)));
  CHECK(tr.r.z() == Approx(0.1 - 200 * 0.01));
  CHECK(tr.rd.x() == Approx(0 - 200 * 0.1 - 0.15 * (-10)));
  CHECK(tr.rd.z() == Approx(0.2 - 200 * (0 - 0.1)));
}

TEST_CASE("a near-singular Jacobian is detected before J^-1 is formed", "[runtime][reference][singularity]") {
  // q3 = 0: arm stretched (a2, a3 aligned), J is singular; nearby cond(J) ~ 1/|q3|.
  VectorXd q(3);
  q << 0.1, -0.3, 1e-5;
  const MatrixXd J = arm().jacobian(q);
  CHECK(condition_number(J) > 1e4);
  TaskReference ref{Vector3d(0.1, 0, 0), Vector3d::Zero()};
  try {
    joint_reference(arm(), q, VectorXd::Zero(3), J, ref, 100.0, 1.25);
    FAIL("no ControlFault");
  } catch (const ControlFault& e) {
    CHECK(e.kind() == FaultKind::SingularJacobian);
    CHECK(e.time() == 1.25);
    CHECK_THAT(e.what(), Contains("near-singular Jacobian") && Contains("cond(J)"));
  }
  q(2) = 0.0;
  CHECK_THROWS_AS(joint_reference(arm(), q, VectorXd::Zero(3), arm().jacobian(q), ref, 1e12, 0.0), ControlFault);  // exactly singular
}

TEST_CASE("task_space_regressor uses the generated smart3_task_regressor; it equals the numeric J^-T Y",
          "[runtime][taskspace]") {
  REQUIRE(arm().model().task_regressor != nullptr);
  std::mt19937 g(15);
  double worst = 0;
  int tested = 0;
  while (tested < 200) {
    const VectorXd q = random_q(g, 3.0), qd = random_q(g);
    const Vector3d r = random_q(g), rd = random_q(g);
    if (condition_number(arm().jacobian(q)) > 1e4) continue;
    ++tested;
    const MatrixXd Yn = task_space_regressor_numeric(arm(), q, qd, r, rd);
    worst = std::max(worst, (task_space_regressor(arm(), q, qd, r, rd) - Yn).cwiseAbs().maxCoeff() / Yn.cwiseAbs().maxCoeff());
  }
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-9);
  // Both paths refuse a near-singular J the same way (cond(J) > max_condition).
  const VectorXd q = (VectorXd(3) << 0.3, 0.4, 1e-10).finished();  // cond(J) about 1e10
  CHECK_THROWS_AS(task_space_regressor(arm(), q, q, Vector3d::Ones(), Vector3d::Ones()), ControlFault);
  CHECK_THROWS_AS(task_space_regressor_numeric(arm(), q, q, Vector3d::Ones(), Vector3d::Ones()), ControlFault);
}

TEST_CASE("task-space regressor Y_x = J^-T Y against B_x r-dot + C_x r + g_x", "[runtime][taskspace]") {
  std::mt19937 g(3);
  const auto P = casestudy::case_parameters(arm(), casestudy::default_config());
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd q = q_elbow_up() + 0.3 * random_q(g), qd = random_q(g);
    const Vector3d r = random_q(g), rd = random_q(g);
    // B_x, C_x, g_x built here from B, C, g, J and a finite-difference J̇.
    const MatrixXd J = arm().jacobian(q), Ji = J.inverse(), B = arm().mass_matrix(q, P.pi_true);
    const MatrixXd Bx = Ji.transpose() * B * Ji;
    const MatrixXd Cx = Ji.transpose() * (arm().coriolis_matrix(q, qd, P.pi_true) - B * Ji * numeric_Jdot(q, qd)) * Ji;
    const VectorXd gx = Ji.transpose() * arm().gravity(q, P.pi_true);
    const VectorXd expect = Bx * rd + Cx * r + gx;
    const MatrixXd Yx = task_space_regressor(arm(), q, qd, r, rd);
    // The SMART-3's generated smart3_task_regressor against the numeric J^-T Y path.
    REQUIRE(arm().model().task_regressor != nullptr);
    const MatrixXd Yx_numeric = task_space_regressor_numeric(arm(), q, qd, r, rd);
    CHECK((Yx - Yx_numeric).norm() < 1e-10 * (1 + Yx_numeric.norm()));
    CHECK(Yx.rows() == 3);
    CHECK(Yx.cols() == 16);
    CHECK((Yx * P.pi_true - expect).norm() < 1e-6 * (1 + expect.norm()));
    // The library's own B_x, C_x, g_x, and the x-based form (x, ẋ instead of q, q̇).
    const auto tsd = task_space_dynamics(arm(), q, qd, P.pi_true);
    CHECK((tsd.Bx - Bx).norm() < 1e-9 * Bx.norm());
    CHECK((tsd.Cx - Cx).norm() < 1e-6 * (1 + Cx.norm()));
    const MatrixXd Yx2 = task_space_regressor_at(arm(), arm().position(q), J * qd, r, rd, q);
    CHECK((Yx2 - Yx).norm() < 1e-8 * (1 + Yx.norm()));
    // B_x symmetric positive definite; Ḃ_x − 2C_x skew (property (3)), Ḃ_x by finite differences.
    CHECK((Bx - Bx.transpose()).norm() < 1e-9 * Bx.norm());
    const double h = 1e-6;
    auto Bx_at = [&](const VectorXd& qq) {
      const MatrixXd Jq = arm().jacobian(qq).inverse();
      return MatrixXd(Jq.transpose() * arm().mass_matrix(qq, P.pi_true) * Jq);
    };
    const MatrixXd Bxd = (Bx_at(q + h * qd) - Bx_at(q - h * qd)) / (2 * h);
    const MatrixXd S = Bxd - 2 * Cx;
    CHECK((S + S.transpose()).norm() < 1e-5 * (1 + Bxd.norm()));
  }
}

TEST_CASE("controller rejects a non-finite measurement without changing its state", "[runtime][controller][faults]") {
  const auto cfg = casestudy::default_config();
  const auto P = casestudy::case_parameters(arm(), cfg);
  ControllerSettings cs = casestudy::controller_settings(cfg, 'c', cfg.q_branch);
  CHECK(cs.gains.adapt());
  ForcePositionController ctrl(arm(), casestudy::make_trajectory(cfg.trajectory), cs, P.pi_nominal);
  const VectorXd q = arm().inverse_kinematics(Vector3d(0.9, 0, 0), cfg.q_branch);
  ctrl.step(0.0, q, VectorXd::Zero(3), Vector3d::Zero());
  const VectorXd theta = ctrl.pi_hat();
  const Vector3d f_bad(std::numeric_limits<double>::infinity(), 0, 0);
  try {
    ctrl.step(0.002, q, VectorXd::Zero(3), f_bad);
    FAIL("no ControlFault");
  } catch (const ControlFault& e) {
    CHECK(e.kind() == FaultKind::NonFiniteSignal);
    CHECK_THAT(e.what(), Contains("signal f"));
  }
  CHECK(ctrl.steps() == 1);
  CHECK(ctrl.pi_hat() == theta);
  CHECK_FALSE(ctrl.setpoint().switch_time());  // an Inf reading is not a sensed contact
}

// The step's arithmetic (fused Y π̂ and Yᵀ v, coefficient-wise J products, a diagonal Γ taken as
// its diagonal) against eqs. (33) and (36) written out with the full regressor matrix Y and J.
TEST_CASE("one controller step is eq. (33) and eq. (36), for a diagonal and a full Gamma", "[runtime][controller]") {
  const auto cfg = casestudy::default_config();
  const auto P = casestudy::case_parameters(arm(), cfg);
  const int p = arm().num_base();
  std::mt19937 g(11);
  // A symmetric positive definite Γ with off-diagonal terms, and the case study's diagonal one.
  MatrixXd A = MatrixXd::Random(p, p);
  const MatrixXd full = 1e-3 * (A * A.transpose() + p * MatrixXd::Identity(p, p));
  for (const bool diagonal : {true, false}) {
    ControllerSettings cs = casestudy::controller_settings(cfg, 'c', cfg.q_branch);
    REQUIRE(cs.gains.adapt());
    if (!diagonal) cs.gains.Gamma = full;
    CAPTURE(diagonal);
    CHECK(cs.gains.Gamma.isDiagonal(0.0) == diagonal);
    ForcePositionController ctrl(arm(), casestudy::make_trajectory(cfg.trajectory), cs, P.pi_nominal);
    const VectorXd q = arm().inverse_kinematics(Vector3d(0.9, 0.05, 0.01), cfg.q_branch);
    for (int k = 0; k < 3; ++k) {
      const VectorXd qk = q + 0.01 * random_q(g), qd = random_q(g);
      const Vector3d f = 10.0 * Vector3d(random_q(g));
      const VectorXd pi_before = ctrl.pi_hat();
      const ControlStep& s = ctrl.step(k * cs.Ts, qk, qd, f);
      const MatrixXd Y = arm().regressor(qk, qd, s.joint.sigma, s.joint.sigmad);
      const MatrixXd J = arm().jacobian(qk);
      const VectorXd slip = qd - s.joint.sigma;
      const VectorXd tau = Y * pi_before - J.transpose() * (cs.gains.kD * (J * slip)) + J.transpose() * f;  // (33)
      CHECK((s.tau - tau).norm() <= 1e-12 * tau.norm());
      CHECK(s.pi_hat == pi_before);
      const VectorXd pi_next = pi_before - cs.Ts * (cs.gains.Gamma * (Y.transpose() * slip));  // (36)
      CHECK((ctrl.pi_hat() - pi_next).norm() <= 1e-12 * pi_next.norm());
      CHECK(&ctrl.last() == &s);
    }
  }
}
