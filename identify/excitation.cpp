#include "excitation.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include "regressor_stack.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace dynreg::ident {

std::vector<JointSample> sample_trajectory(const FourierTrajectory& traj, double duration, double dt) {
  const long count = std::lround(duration / dt);
  std::vector<JointSample> s;
  s.reserve(static_cast<size_t>(count + 1));
  for (long i = 0; i <= count; ++i) s.push_back(traj.at(static_cast<double>(i) * dt));
  return s;
}

double condition_number(const Eigen::MatrixXd& W) {
  Eigen::BDCSVD<Eigen::MatrixXd> svd(W);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || !(s[s.size() - 1] > 0)) return std::numeric_limits<double>::infinity();
  return s[0] / s[s.size() - 1];
}

namespace {

constexpr int kConstraintsPerJoint = 5;

// One period on the design grid (the endpoint is the start again, so it is left out).
std::vector<JointSample> design_grid(const FourierTrajectory& traj, int samples) {
  std::vector<JointSample> s;
  for (int i = 0; i < samples; ++i) s.push_back(traj.at(traj.period() * i / samples));
  return s;
}

Eigen::VectorXd violations_on(const RobotModel& r, const std::vector<JointSample>& grid,
                              const std::vector<JointLimits>& limits, const Eigen::VectorXd& nominal_pi) {
  const int n = r.dof;
  Eigen::VectorXd c = Eigen::VectorXd::Constant(kConstraintsPerJoint * n, -std::numeric_limits<double>::infinity());
  bool effort = false;
  for (const auto& l : limits) effort |= l.effort.has_value();
  for (const auto& s : grid) {
    Eigen::VectorXd tau = effort ? inverse_dynamics(r, s, nominal_pi) : Eigen::VectorXd::Zero(n);
    for (int j = 0; j < n; ++j) {
      const JointLimits& l = limits[static_cast<size_t>(j)];
      const double range = l.position_max - l.position_min;
      double* cj = c.data() + kConstraintsPerJoint * j;
      cj[0] = std::max(cj[0], (s.q[j] - l.position_max) / range);
      cj[1] = std::max(cj[1], (l.position_min - s.q[j]) / range);
      cj[2] = std::max(cj[2], std::abs(s.qd[j]) / l.velocity - 1);
      cj[3] = std::max(cj[3], std::abs(s.qdd[j]) / l.acceleration - 1);
      cj[4] = l.effort ? std::max(cj[4], std::abs(tau[j]) / *l.effort - 1) : -1.0;  // no limit: always met
    }
  }
  return c;
}

struct Problem {
  const RobotModel& robot;
  const std::vector<JointLimits>& limits;
  const Eigen::VectorXd& nominal_pi;
  FourierTrajectory traj;
  int samples;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;

  std::vector<JointSample> grid_at(const double* x) {
    traj.set_free_parameters(Eigen::Map<const Eigen::VectorXd>(x, traj.num_free_parameters()));
    return design_grid(traj, samples);
  }
};

double objective(unsigned nx, const double* x, double*, void* data) {
  auto& pb = *static_cast<Problem*>(data);
  ++pb.evaluations;
  auto grid = pb.grid_at(x);
  const double c = condition_number(stacked_regressor(pb.robot, grid));
  const double value = std::isfinite(c) ? std::log10(c) : 20.0;
  // Keep the best point whose limits are met (COBYLA may end slightly infeasible).
  if (value < pb.best && violations_on(pb.robot, grid, pb.limits, pb.nominal_pi).maxCoeff() <= 1e-9) {
    pb.best = value;
    pb.best_x = Eigen::Map<const Eigen::VectorXd>(x, nx);
  }
  return value;
}

void constraints(unsigned m, double* result, unsigned, const double* x, double*, void* data) {
  auto& pb = *static_cast<Problem*>(data);
  Eigen::VectorXd c = violations_on(pb.robot, pb.grid_at(x), pb.limits, pb.nominal_pi);
  for (unsigned i = 0; i < m; ++i) result[i] = c[i];
}

void check_limits(const std::vector<JointLimits>& limits, int n) {
  if (static_cast<int>(limits.size()) != n) throw std::invalid_argument("one set of limits per joint is needed");
  for (const auto& l : limits)
    if (!(l.position_min < l.position_max && l.velocity > 0 && l.acceleration > 0))
      throw std::invalid_argument("limits need min < max and positive velocity and acceleration");
}

// A random motion about the middle of the position range, scaled down until it uses
// start_fraction of the tightest limit: a feasible, moving start.
FourierTrajectory starting_point(const RobotModel& r, const std::vector<JointLimits>& limits,
                                 const Eigen::VectorXd& nominal_pi, const ExcitationSettings& st) {
  FourierTrajectory t(r.dof, st.harmonics, st.base_frequency);
  std::mt19937 rng(st.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x(t.num_free_parameters());
  const int m = FourierTrajectory::free_parameters_per_joint(st.harmonics);
  for (int j = 0; j < r.dof; ++j) {
    const auto& l = limits[static_cast<size_t>(j)];
    x[j * m] = 0.5 * (l.position_min + l.position_max);
    for (int k = 1; k < m; ++k) x[j * m + k] = l.velocity * u(rng);
  }
  t.set_free_parameters(x);
  // Every constraint but the effort one scales linearly with the motion about q0; find the scale
  // by bisection so the effort (nonlinear in the motion) is covered too.
  double lo = 0, hi = 1;
  auto ok = [&](double s) {
    FourierTrajectory c = t;
    c.scale_motion(s);
    Eigen::VectorXd v = violations_on(r, design_grid(c, st.samples_per_period), limits, nominal_pi);
    return v.maxCoeff() <= -(1 - st.start_fraction) * 0.5;
  };
  for (int i = 0; i < 60 && ok(hi); ++i) hi *= 2;
  for (int i = 0; i < 40; ++i) (ok(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  t.scale_motion(lo);
  return t;
}

}  // namespace

Eigen::VectorXd limit_violations(const RobotModel& robot, const FourierTrajectory& traj,
                                 const std::vector<JointLimits>& limits, const Eigen::VectorXd& nominal_pi,
                                 int samples) {
  return violations_on(robot, design_grid(traj, samples), limits, nominal_pi);
}

ExcitationResult design_excitation(const RobotModel& robot, const std::vector<JointLimits>& limits,
                                   const Eigen::VectorXd& nominal_pi, const ExcitationSettings& st) {
  check_limits(limits, robot.dof);
  FourierTrajectory start = starting_point(robot, limits, nominal_pi, st);
  Problem pb{robot, limits, nominal_pi, start, st.samples_per_period, 0, std::numeric_limits<double>::infinity(), {}};
  const unsigned nx = static_cast<unsigned>(start.num_free_parameters());
  nlopt::opt opt(nlopt::LN_COBYLA, nx);
  // Bounds: q0 inside the position range, each coefficient at most the velocity limit (|qd_j| <=
  // sum_k |a_jk| + |b_jk|). They also give COBYLA its initial step sizes.
  std::vector<double> lb(nx), ub(nx);
  const int m = FourierTrajectory::free_parameters_per_joint(st.harmonics);
  for (int j = 0; j < robot.dof; ++j) {
    const auto& l = limits[static_cast<size_t>(j)];
    lb[j * m] = l.position_min, ub[j * m] = l.position_max;
    for (int k = 1; k < m; ++k) lb[j * m + k] = -l.velocity, ub[j * m + k] = l.velocity;
  }
  opt.set_lower_bounds(lb);
  opt.set_upper_bounds(ub);
  opt.set_min_objective(objective, &pb);
  opt.add_inequality_mconstraint(constraints, &pb, std::vector<double>(kConstraintsPerJoint * robot.dof, 1e-10));
  opt.set_maxeval(st.max_evaluations);
  opt.set_xtol_rel(1e-6);
  Eigen::VectorXd x0 = start.free_parameters();
  std::vector<double> x(x0.data(), x0.data() + nx);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    // COBYLA stopped on round-off: the best point seen so far is the answer.
  }
  ExcitationResult res{start, 0, pb.evaluations, false};
  if (pb.best_x.size() == static_cast<Eigen::Index>(nx)) res.trajectory.set_free_parameters(pb.best_x);
  auto grid = design_grid(res.trajectory, st.samples_per_period);
  res.condition_number = condition_number(stacked_regressor(robot, grid));
  res.feasible = violations_on(robot, grid, limits, nominal_pi).maxCoeff() <= 1e-9;
  return res;
}

}  // namespace dynreg::ident
