// The runtime on arms other than the SMART-3 (issue 11): the task frame, orientation error,
// redundancy resolution, gravity/task-point identification and fused products against
// independent evidence (the numeric oracle's DH kinematics of tests/oracle, the robot files'
// data as typed into tests/robots/robot_table.hpp, finite differences); then the paper's claims
// on the 6-DOF Puma 560 case study, and the 7-DOF iiwa with its redundancy resolved.
#include <catch2/catch.hpp>
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <map>
#include <limits>
#include <random>

#include "case_study.hpp"
#include "control/orientation_error.hpp"
#include "control/redundancy.hpp"
#include "control/task_frame.hpp"
#include "control/task_point.hpp"
#include "robot_registry.hpp"
#include "robot_table.hpp"

using namespace dynreg;
using namespace dynreg::control;
using casestudy::CaseResult;
using Catch::Matchers::Contains;

namespace {
const Manipulator& arm(const std::string& name) {
  static std::map<std::string, Manipulator> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, Manipulator(casestudy::robot_model(name))).first;
  return it->second;
}
VectorXd random_vector(std::mt19937& g, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = u(g);
  return v;
}
// R_n(q) of the oracle's DH kinematics (independent of the generated code).
Eigen::Matrix3d oracle_rotation(const robots_test::RobotSpec& spec, const VectorXd& q) {
  const auto k = oracle::detail::kinematics(spec.oracle(), q.data());
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = k.R.back()[3 * r + c];
  return R;
}
const char* const kStandardDhArms[] = {"smart3", "puma560", "stanford", "iiwa", "scara"};
const char* const kSixJointArms[] = {"puma560", "stanford", "iiwa"};  // m = 6 needs n >= 6
}  // namespace

TEST_CASE("task frame: the product of exponentials equals the DH kinematics' R(q) R(q_ref)^T", "[runtime][arms][taskframe]") {
  std::mt19937 g(21);
  for (const char* name : kSixJointArms) {
    const auto spec = robots_test::robot_named(name);
    const Manipulator& a = arm(name);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q_ref = random_vector(g, a.dof(), 1.5), q = random_vector(g, a.dof(), 1.5);
      const TaskFrame frame(a, TaskKind::PositionOrientation, q_ref);
      const Eigen::Matrix3d expect = oracle_rotation(spec, q) * oracle_rotation(spec, q_ref).transpose();
      INFO(name);
      CHECK((frame.orientation(q) - expect).norm() < 1e-12);
      CHECK((frame.orientation(q_ref) - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    }
  }
}

TEST_CASE("task frame: J-dot of the 6 x n Jacobian against finite differences", "[runtime][arms][taskframe]") {
  std::mt19937 g(22);
  for (const char* name : kSixJointArms) {
    const Manipulator& a = arm(name);
    const TaskFrame frame(a, TaskKind::PositionOrientation, VectorXd::Zero(a.dof()));
    for (int trial = 0; trial < 5; ++trial) {
      const VectorXd q = random_vector(g, a.dof(), 1.5), qd = random_vector(g, a.dof(), 1.0);
      const double h = 1e-6;
      const MatrixXd numeric = (frame.jacobian(q + h * qd) - frame.jacobian(q - h * qd)) / (2 * h);
      INFO(name);
      CHECK((frame.jacobian_dot(q, qd) - numeric).norm() < 1e-7);
      // ω = J_ω q̇ is the angular velocity of R̃: Ṙ̃ R̃ᵀ = [ω]× (finite differences).
      const Eigen::Matrix3d W = (frame.orientation(q + h * qd) - frame.orientation(q - h * qd)) / (2 * h) *
                                frame.orientation(q).transpose();
      const Vector3d w = frame.jacobian(q).bottomRows(3) * qd;
      CHECK((Vector3d(W(2, 1), W(0, 2), W(1, 0)) - w).norm() < 1e-7);
    }
  }
}

TEST_CASE("orientation error: e_o ~ rotation vector, its rate and W_o-dot = e_o^T omega", "[runtime][arms][orientation]") {
  std::mt19937 g(23);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d axis = random_vector(g, 3, 1.0).normalized();
    const double angle = 0.05 + 1.5 * std::abs(random_vector(g, 1, 1.0)(0));
    const Eigen::Matrix3d Rd = Eigen::AngleAxisd(0.7, random_vector(g, 3, 1.0).normalized()).toRotationMatrix();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * Rd;
    const OrientationError e = orientation_error(R, Rd);
    CHECK(e.angle() == Approx(angle).epsilon(1e-12));
    CHECK((e.e - 2 * std::sin(angle / 2) * axis).norm() < 1e-12);
    // Along R(t) = exp([ω]× t) R: ė_o = rate·ω and d/dt W_o = e_oᵀω (finite differences).
    const Vector3d w = random_vector(g, 3, 1.0);
    const double h = 1e-6;
    auto at = [&](double t) { return orientation_error(Eigen::AngleAxisd(w.norm() * t, w.normalized()) * R, Rd); };
    CHECK(((at(h).e - at(-h).e) / (2 * h) - e.rate * w).norm() < 1e-7);
    CHECK((at(h).potential() - at(-h).potential()) / (2 * h) == Approx(e.e.dot(w)).margin(1e-7));
  }
}

TEST_CASE("redundancy: J sigma = r, N in the null space and dynamically consistent, sigma-dot is d sigma/dt", "[runtime][arms][redundancy]") {
  const Manipulator& a = arm("iiwa");
  std::mt19937 g(24);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q0 = random_vector(g, 7, 1.2), qd0 = random_vector(g, 7, 1.0), qdd = random_vector(g, 7, 2.0);
    const VectorXd r0 = random_vector(g, 6, 0.5), rd = random_vector(g, 6, 0.5);
    const TaskFrame frame(a, TaskKind::PositionOrientation, VectorXd::Zero(7));
    const VectorXd pi_w = a.base_parameters(a.nominal_standard_parameters());
    const PostureTask P{random_vector(g, 7, 1.0), 3.0, 1.0, pi_w};
    // Along q(t) = q0 + q̇0 t + ½q̈ t², r(t) = r0 + ṙ t.
    auto sigma_at = [&](double t) {
      const VectorXd q = q0 + qd0 * t + 0.5 * qdd * t * t, qd = qd0 + qdd * t;
      return redundant_reference(a, frame.jacobian(q), frame.jacobian_dot(q, qd), q, qd, r0 + rd * t, rd, P);
    };
    const RedundantReference ref = sigma_at(0.0);
    const MatrixXd J = frame.jacobian(q0);
    CHECK((J * ref.sigma - r0).norm() < 1e-10);
    // N = 1 - J^+ J up to rounding, which grows with the conditioning of J.
    const Eigen::JacobiSVD<MatrixXd> svd(J);
    const double cond = svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
    INFO("|J N| = " << (J * ref.null_projector).norm() << ", cond(J) = " << cond);
    CHECK((J * ref.null_projector).norm() < 100 * std::numeric_limits<double>::epsilon() * cond * J.norm());
    // Null-space torques Nᵀτ do not accelerate the task: J W⁻¹ Nᵀ = 0 (W = B(q, π_W)).
    const MatrixXd W = a.mass_matrix(q0, pi_w);
    CHECK((J * W.inverse() * ref.null_projector.transpose()).norm() < 1e-9);
    const double h = 1e-6;
    const VectorXd numeric = (sigma_at(h).sigma - sigma_at(-h).sigma) / (2 * h);
    INFO("sigma-dot " << ref.sigmad.transpose() << "\nnumeric   " << numeric.transpose());
    CHECK((ref.sigmad - numeric).norm() < 1e-6 * (1 + numeric.norm()));
  }
}

TEST_CASE("gravity and the task point identified from the generated code equal the robot files'", "[runtime][arms][taskpoint]") {
  std::mt19937 g(25);
  // The SCARA's axes are all parallel to g0: gravity and inertia cannot place the task point.
  CHECK_THROWS_WITH(identify_task_point(arm("scara")), Contains("cannot be identified"));
  for (const char* name : {"smart3", "puma560", "stanford", "iiwa"}) {
    const auto spec = robots_test::robot_named(name);
    const TaskPoint tp = identify_task_point(arm(name));
    INFO(name << ": g0 " << tp.gravity.transpose() << ", c " << tp.offset.transpose());
    CHECK((tp.gravity - Vector3d(spec.gravity[0], spec.gravity[1], spec.gravity[2])).norm() < 1e-9);
    // c = x relative to link n's reference point, frame-n axes: 0 (own frame) or R_nᵀ(p_n − p_{n−1}).
    const VectorXd q = random_vector(g, spec.n(), 1.0);
    const auto k = oracle::detail::kinematics(spec.oracle(), q.data());
    Vector3d c = Vector3d::Zero();
    if (spec.previous_frame) {
      const int n = spec.n();
      Vector3d dp;
      for (int i = 0; i < 3; ++i) dp(i) = k.p[n][i] - k.p[n - 1][i];
      c = oracle_rotation(spec, q).transpose() * dp;
    }
    CHECK((tp.offset - c).norm() < 1e-9);
  }
}

TEST_CASE("the fused-product fallbacks equal Y pi and Y^T v", "[runtime][arms][model]") {
  std::mt19937 g(26);
  for (const char* name : kStandardDhArms) {
    const Manipulator& a = arm(name);
    const int n = a.dof(), p = a.num_base();
    const VectorXd q = random_vector(g, n, 2), qd = random_vector(g, n, 1), s = random_vector(g, n, 1),
                   sd = random_vector(g, n, 1), pi = random_vector(g, p, 1), v = random_vector(g, n, 1);
    const MatrixXd Y = a.regressor(q, qd, s, sd);
    CHECK((a.regressor_times(q, qd, s, sd, pi) - Y * pi).norm() < 1e-12 * (1 + (Y * pi).norm()));
    CHECK((a.regressor_transpose_times(q, qd, s, sd, v) - Y.transpose() * v).norm() < 1e-12 * (1 + (Y.transpose() * v).norm()));
  }
}

TEST_CASE("configurations: the shipped files load; bad robot, task and sizes name file, line and key", "[runtime][arms][config]") {
  for (const char* f : {"smart3", "puma560", "iiwa"}) {
    const auto cfg = casestudy::load_config(std::string(DYNREG_SOURCE_DIR "/runtime/casestudy/configs/") + f + ".yaml");
    CHECK(cfg.robot == f);
    CHECK(cfg.gamma_diagonal.size() == arm(f).num_base());
    CHECK((cfg.gamma_diagonal.array() > 0).all());
  }
  // By robot file: its name picks the linked model (path relative to the configuration's directory).
  CHECK(casestudy::load_config_text("robot: robots/smart3.yaml\ninitial_branch: [0, -1, 1.8]\n", DYNREG_SOURCE_DIR "/x.yaml").robot == "smart3");
  CHECK_THROWS_WITH(casestudy::load_config_text("robot: robots/none.yaml\n", DYNREG_SOURCE_DIR "/x.yaml"),
                    Contains("x.yaml:1:8: robot: cannot read robot file"));
  CHECK_THROWS_WITH(casestudy::load_config_text("robot: ur5\n", "x.yaml"), Contains("x.yaml:1:8: robot: unknown robot 'ur5'") && Contains("puma560"));
  CHECK_THROWS_WITH(casestudy::load_config_text("robot: smart3\ntask: position_orientation\n", "x.yaml"),
                    Contains("x.yaml:2:7: task:") && Contains("smart3 has 3"));
  CHECK_THROWS_WITH(casestudy::load_config_text("robot: puma560\ninitial_branch: [0, 1, 2]\n", "x.yaml"),
                    Contains("x.yaml:2:17: initial_branch: expected a list of 6 numbers"));
  CHECK_THROWS_WITH(casestudy::load_config_text("robot: iiwa\nposture: {gain: -1}\n", "x.yaml"),
                    Contains("x.yaml:2:17: posture.gain: must be >= 0"));
  CHECK_THROWS_WITH(casestudy::load_config_text("gains: {gamma: [1, 2]}\n", "x.yaml"), Contains("gains.gamma: expected a list of 16"));
}

// ---------------------------------------------------------------------------------------------
// The paper's claims on the 6-DOF and 7-DOF case studies (shipped configurations, full length).

namespace {
const casestudy::CaseStudyConfig& config(const std::string& robot) {
  static std::map<std::string, casestudy::CaseStudyConfig> cache;
  auto it = cache.find(robot);
  if (it == cache.end())
    it = cache.emplace(robot, casestudy::load_config(DYNREG_SOURCE_DIR "/runtime/casestudy/configs/" + robot + ".yaml")).first;
  return it->second;
}
const CaseResult& result(const std::string& robot, char id) {
  static std::map<std::pair<std::string, char>, CaseResult> cache;
  const auto key = std::make_pair(robot, id);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, casestudy::run_case(arm(robot), config(robot), id)).first;
  return it->second;
}
double settling_time(const RunResult& run, double fd, double band) {
  double t = 0;
  for (const auto& s : run.samples)
    if (std::abs(s.f_true.x() - fd) > band) t = s.step.t;  // the plane's force (case (e) has no sensor)
  return t;
}
const double kApproachEnd = 1.5;  // s: from here on n'x_d is constant (assumption of eq. (32))
const char* const kArms[] = {"puma560", "iiwa"};
}  // namespace

TEST_CASE("6-DOF and 7-DOF: the payload is a rigid body on the last link, centred at the task point", "[runtime][arms][payload]") {
  // Physics of a load centred at x(q): gravity torque −m J_vᵀ g0 (g0 from the robot file, typed
  // in robot_table.hpp), inertia m J_vᵀJ_v plus a positive semidefinite rotational part bounded
  // by 3x its largest central moment; only link n's block of θ changes.
  std::mt19937 g(27);
  for (const char* robot : kArms) {
    const Manipulator& a = arm(robot);
    const auto spec = robots_test::robot_named(robot);
    const auto& cfg = config(robot);
    const auto P = casestudy::case_parameters(a, cfg);
    const VectorXd dtheta = P.theta_true - P.theta_nominal;
    const int n = a.dof();
    CHECK(dtheta.head(10 * (n - 1)).norm() == 0.0);
    CHECK(dtheta(10 * (n - 1)) == Approx(cfg.payload.mass).epsilon(1e-14));
    const Vector3d g0(spec.gravity[0], spec.gravity[1], spec.gravity[2]);
    const double m = cfg.payload.mass, Imax = cfg.payload.central_moments.maxCoeff();
    for (int trial = 0; trial < 10; ++trial) {
      const VectorXd q = random_vector(g, n, 2.5);
      const MatrixXd J = a.jacobian(q);
      INFO(robot);
      CHECK((a.gravity(q, P.pi_true) - a.gravity(q, P.pi_nominal) + m * J.transpose() * g0).norm() < 1e-9);
      const MatrixXd dB = a.mass_matrix(q, P.pi_true) - a.mass_matrix(q, P.pi_nominal) - m * J.transpose() * J;
      const VectorXd eig = Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (dB + dB.transpose())).eigenvalues();
      CHECK(eig.minCoeff() > -1e-9);
      CHECK(eig.maxCoeff() < n * Imax + 1e-9);  // ½q̇ᵀdBq̇ = ½ωᵀIω, |ω|² ≤ n|q̇|² (unit axes)
    }
  }
}

TEST_CASE("6-DOF and 7-DOF: all cases complete, force settles at f_d (Fig. 1)", "[runtime][arms][claim]") {
  // Tolerance as for the SMART-3: ±1.5 N from 1.6 s on, ±0.1 N at the end, RMS in sliding < 0.5 N;
  // (e) closes the force loop on the momentum observer's estimate.
  for (const char* robot : kArms) {
    for (char id : {'a', 'b', 'c', 'e'}) {
      const auto& r = result(robot, id);
      const auto& s = r.summary;
      INFO(robot << " case " << id << ": " << r.run.message << " settling " << settling_time(r.run, s.force_desired_N, 1.5)
                 << " s, final " << s.force_final_N << " N, rms " << s.force_rms_error_sliding_N);
      REQUIRE(r.run.status == RunStatus::Completed);
      CHECK(r.run.t_end == Approx(config(robot).duration));
      CHECK(s.force_desired_N == Approx(30.0));
      CHECK(settling_time(r.run, s.force_desired_N, 1.5) <= 1.6);
      CHECK(s.force_final_N == Approx(s.force_desired_N).margin(0.1));
      CHECK(s.force_rms_error_sliding_N < 0.5);
    }
  }
}

TEST_CASE("6-DOF and 7-DOF: z error larger without compensation, recovered by adaptation (Fig. 3)", "[runtime][arms][claim]") {
  for (const char* robot : kArms) {
    const auto &a = result(robot, 'a').summary, &b = result(robot, 'b').summary, &c = result(robot, 'c').summary;
    INFO(robot << ": max |z error| in sliding a " << a.z_error_max_sliding_m << ", b " << b.z_error_max_sliding_m << ", c "
               << c.z_error_max_sliding_m << "; final a " << a.z_error_final_m << ", b " << b.z_error_final_m << ", c "
               << c.z_error_final_m);
    const auto& cfg = config(robot);
    CHECK(b.z_error_max_sliding_m > 10.0 * a.z_error_max_sliding_m);
    CHECK(b.z_error_max_sliding_m > 10.0 * c.z_error_max_sliding_m);
    // (b) sags under the uncompensated payload: m g/(λ1 k_D) (g from the robot file: 9.81).
    CHECK(b.z_error_max_sliding_m == Approx(cfg.payload.mass * 9.81 / (cfg.gains.lambda1 * cfg.gains.kD)).epsilon(0.1));
    CHECK(std::abs(c.z_error_final_m - a.z_error_final_m) < 1e-5);
    CHECK(std::abs(c.z_error_final_m) < 0.02 * std::abs(b.z_error_final_m));
  }
}

TEST_CASE("6-DOF and 7-DOF: the orientation error stays below 1e-3 rad while sliding", "[runtime][arms][claim]") {
  for (const char* robot : kArms)
    for (char id : {'a', 'b', 'c', 'e'}) {
      INFO(robot << " case " << id << ": " << result(robot, id).summary.orientation_error_max_sliding_rad << " rad");
      CHECK(result(robot, id).summary.orientation_error_max_sliding_rad < 1e-3);
    }
}

TEST_CASE("6-DOF and 7-DOF: bounded parameter error, V non-increasing after contact (Fig. 4, eq. (32))", "[runtime][arms][claim]") {
  for (const char* robot : kArms) {
    const auto& c = result(robot, 'c');
    INFO(robot);
    CHECK(c.summary.param_error_norm_max <= 1.5 * c.summary.param_error_norm_initial);
    // ‖π̃‖ ≤ sqrt(2 V(t1) λmax(Γ)) for t ≥ t1 = 1.5 s (the Lyapunov bound).
    double V1 = 0;
    for (const auto& smp : c.run.samples)
      if (smp.step.t >= kApproachEnd - 1e-9) {
        V1 = smp.lyapunov.V;
        break;
      }
    const double bound = std::sqrt(2.0 * V1 * (1.0 + 1e-6) * config(robot).gamma_diagonal.maxCoeff());
    for (const auto& smp : c.run.samples)
      if (smp.step.t >= kApproachEnd) REQUIRE(smp.param_error_norm <= bound);
    // V: per-sample increase after the approach at most 1e-3 V(1.5 s) in (a) and (c).
    for (char id : {'a', 'c'}) {
      const auto& run = result(robot, id).run;
      double V0 = 0, worst = 0;
      for (size_t k = 1; k < run.samples.size(); ++k) {
        if (run.samples[k - 1].step.t < kApproachEnd - 1e-9) continue;
        if (V0 == 0) V0 = run.samples[k - 1].lyapunov.V;
        worst = std::max(worst, run.samples[k].lyapunov.V - run.samples[k - 1].lyapunov.V);
      }
      INFO("case " << id << ": V(1.5 s) = " << V0 << ", largest one-step increase " << worst);
      CHECK(V0 > 0.0);
      CHECK(worst <= 1e-3 * V0);
    }
  }
}

TEST_CASE("7-DOF: null-space motion does not disturb the task", "[runtime][arms][redundancy][claim]") {
  // Case (a) with a posture target 0.3 rad along the self-motion at q0 (the null vector of the
  // 6 x 7 Jacobian, from its SVD here), for k_P = 0 (no posture term) and k_P = 5 /s. Tolerance:
  // the task histories (x − x_d and e_o) agree within 1e-6 m and 1e-4 rad (measured 3.2e-7 m and
  // 3.0e-5 rad; the task errors themselves reach 3e-2 m in the approach and 6e-4 rad), while the
  // final postures differ by more than 0.1 rad (measured 0.25) and k_P = 5 ends closer to q_P.
  auto cfg = config("iiwa");
  cfg.duration = 2.0;
  const Manipulator& a = arm("iiwa");
  const VectorXd q0 = casestudy::initial_configuration(a, cfg);
  const Eigen::JacobiSVD<MatrixXd> svd(TaskFrame(a, cfg.task, q0).jacobian(q0), Eigen::ComputeFullV);
  const VectorXd target = q0 + 0.3 * svd.matrixV().col(6);
  cfg.posture.target = target;
  std::vector<CaseResult> runs;
  for (double kP : {0.0, 5.0}) {
    cfg.posture.gain = kP;
    runs.push_back(casestudy::run_case(a, cfg, 'a'));
    REQUIRE(runs.back().run.status == RunStatus::Completed);
  }
  const auto &A = runs[0].run.samples, &B = runs[1].run.samples;
  REQUIRE(A.size() == B.size());
  double dx = 0, dtheta = 0;
  for (size_t k = 0; k < A.size(); ++k) {
    dx = std::max(dx, ((A[k].step.x - A[k].step.desired.x) - (B[k].step.x - B[k].step.desired.x)).norm());
    dtheta = std::max(dtheta, (A[k].step.orientation.e - B[k].step.orientation.e).norm());
  }
  const double dq = (A.back().step.q - B.back().step.q).norm();
  const double posture_error_a = (A.back().step.q - target).norm(), posture_error_b = (B.back().step.q - target).norm();
  INFO("task difference " << dx << " m, " << dtheta << " rad; posture difference " << dq << " rad; distance to q_P "
                          << posture_error_a << " (k_P = 0), " << posture_error_b << " (k_P = 5)");
  CHECK(dq > 0.1);
  CHECK(posture_error_b < posture_error_a - 0.05);
  CHECK(dx < 1e-6);
  CHECK(dtheta < 1e-4);
}
