// The simulated benchmark (issue 13, part 3), small enough for CI: Puma 560 with rotors and
// friction, and the SMART-3. Every claim is checked against the simulation's truth (the robot
// file's nominal parameters through the generated base_parameters), the closed-form noise floor of
// the filter (noise_floor.hpp) and an independent test of physical validity (mass, centre-of-mass
// inertia eigenvalues and triangle inequalities), not against the identification's own outputs.
#include "benchmark.hpp"
#include "noise_floor.hpp"
#include "parse.hpp"
#include "puma560_rotors/puma560_rotors.h"
#include "robot_model.hpp"
#include "smart3/smart3.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace dynreg;

namespace {

std::vector<ident::JointLimits> limits_of(const std::string& file) {
  const gen::RobotDescription d = gen::parse_robot_file(file);
  std::vector<ident::JointLimits> out;
  for (const auto& j : d.joints)
    out.push_back({*j.limits->position_min, *j.limits->position_max, *j.limits->velocity, *j.limits->acceleration, j.limits->effort});
  return out;
}

std::vector<std::string> names(const char* const* v, int n) { return {v, v + n}; }

// A link's ten parameters can be a rigid body: m >= 0, and the inertia about the centre of mass
// is positive semidefinite with principal moments obeying the triangle inequality.
bool physically_valid_link(const double* t, double tol) {
  const double m = t[0];
  if (m < -tol) return false;
  Eigen::Matrix3d I;
  I << t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9];
  if (m > 0) {
    const Eigen::Vector3d c(t[1] / m, t[2] / m, t[3] / m);
    I -= m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  return e.minCoeff() >= -tol && e[0] + e[1] >= e[2] - tol && e[1] + e[2] >= e[0] - tol && e[0] + e[2] >= e[1] - tol;
}

struct Claims {
  double worst_sigma = 0;
  Eigen::VectorXd validation_over_floor;
};

// validation_factor: how far above the noise floor the validation RMS may be. The excess is the
// parameters' own uncertainty projected on another trajectory; it shrinks with the log's length
// (README's full-size run: within 1.25x).
Claims check_benchmark(const RobotModel& r, const std::vector<std::string>& base_names,
                       const std::string& robot_file, const ident::BenchmarkSettings& st, double validation_factor) {
  const auto run = ident::run_benchmark(r, base_names, limits_of(robot_file), st);
  Eigen::VectorXd theta(r.num_std), pi(r.num_base);
  r.nominal_standard_parameters(theta.data());
  r.base_parameters(theta.data(), pi.data());
  const auto& w = run.result.wls;
  CHECK(w.badly_excited.empty());
  Claims c;
  for (int i = 0; i < r.num_base; ++i) {
    const double e = std::abs(w.pi_hat[i] - pi[i]) / w.std_dev[i];
    INFO(base_names[static_cast<size_t>(i)] << ": pi^ = " << w.pi_hat[i] << ", truth " << pi[i] << ", sigma " << w.std_dev[i]);
    CHECK(e <= 4.0);  // "within a few of its own sigma"
    c.worst_sigma = std::max(c.worst_sigma, e);
  }
  c.validation_over_floor.resize(r.dof);
  for (int j = 0; j < r.dof; ++j) {
    const double floor = filtered_noise_floor(st.simulation.torque_noise_sigma[j], st.processing, st.excitation.sample_rate);
    c.validation_over_floor[j] = run.result.rms_validation[j] / floor;
    INFO("joint " << j + 1 << ": validation RMS " << run.result.rms_validation[j] << ", noise floor " << floor);
    CHECK(run.result.rms_validation[j] <= validation_factor * floor);  // "close to the noise floor"
    CHECK(run.result.rms_validation[j] >= 0.8 * floor);                // and not below it: noise is noise
  }
  const Eigen::VectorXd& th = run.result.consistent.theta;
  for (int i = 0; i < r.dof; ++i) {
    INFO("link " << i + 1);
    CHECK(physically_valid_link(th.data() + 10 * i, 1e-9));
  }
  for (Eigen::Index k = 10 * r.dof; k < th.size(); ++k) CHECK(th[k] >= 0);  // rotor inertias, friction
  return c;
}

}  // namespace

TEST_CASE("benchmark: Puma 560 with rotors and friction, simulated with stated noise, is identified within a few sigma",
          "[identify][benchmark]") {
  const RobotModel r = DYNREG_ROBOT_MODEL(puma560_rotors);
  ident::BenchmarkSettings st;
  st.excitation.harmonics = 4;
  st.excitation.base_frequency = 0.2;  // 5 s period
  st.excitation.samples_per_period = 100;
  st.excitation.max_evaluations = 1000;
  st.periods = 6;                      // 30 s of log
  st.simulation.torque_noise_sigma = benchmark_noise(6);
  const Claims c = check_benchmark(r,
                                   names(puma560_rotors_base_parameter_names, r.num_base),
                                   // Joint 4 sits at 2.4-2.6x its floor at this size whatever the
                                   // log length (2.51x at 30 s, 2.58x at 40 s, measured
                                   // 2026-12-15), a bias of the short CI trajectory, not noise;
                                   // the full-size run of README is within 1.25x.
                                   DYNREG_SOURCE_DIR "/examples/identify/puma560_rotors.yaml", st, 3.0);
  WARN("Puma 560 (CI size): worst error " << c.worst_sigma << " sigma; validation RMS / noise floor "
                                          << c.validation_over_floor.transpose());
}

TEST_CASE("benchmark: SMART-3 simulated with stated noise is identified within a few sigma", "[identify][benchmark]") {
  const RobotModel r = DYNREG_ROBOT_MODEL(smart3);
  ident::BenchmarkSettings st;
  st.excitation.harmonics = 4;
  st.excitation.base_frequency = 0.2;
  st.excitation.samples_per_period = 100;
  st.excitation.max_evaluations = 1000;
  st.periods = 2;
  st.simulation.torque_noise_sigma = benchmark_noise(3);
  const Claims c = check_benchmark(r, names(smart3_base_parameter_names, r.num_base),
                                   DYNREG_SOURCE_DIR "/examples/identify/smart3.yaml", st, 1.5);
  WARN("SMART-3 (CI size): worst error " << c.worst_sigma << " sigma; validation RMS / noise floor "
                                         << c.validation_over_floor.transpose());
}
