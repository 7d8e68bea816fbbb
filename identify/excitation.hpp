#pragma once
// Excitation design: the Fourier coefficients x (fourier.hpp) that minimize
//
//   cond(W(x)) = sigma_max(W) / sigma_min(W),   W = stacked base regressor over one period
//
// subject to, for every joint j and sample t_s of the period,
//   q_min_j <= q_j(t_s) <= q_max_j,  |qd_j(t_s)| <= v_j,  |qdd_j(t_s)| <= a_j,
//   and |tau_j(t_s)| <= effort_j with tau = W pi_nominal when an effort limit is given.
//
// Solver: NLopt's COBYLA (LN_COBYLA, Powell's derivative-free linear-approximation method). Why:
// the objective has no cheap gradient (it is a singular-value ratio of a regressor whose Coulomb
// columns are sign functions), and COBYLA takes nonlinear inequality constraints directly, so the
// limits are honoured without penalty weights to tune. The objective minimized is log10 cond(W)
// (same minimizer, better scaled). The best feasible point seen is kept, whatever COBYLA ends on.
#include "fourier.hpp"
#include "robot_model.hpp"

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace dynreg::ident {

struct JointLimits {
  double position_min = 0, position_max = 0, velocity = 0, acceleration = 0;
  std::optional<double> effort;
};

struct ExcitationSettings {
  double base_frequency = 0.1;  // Hz: period 10 s
  int harmonics = 5;
  int samples_per_period = 200;  // design grid (the written trajectory is sampled finer)
  int max_evaluations = 3000;
  unsigned seed = 1;             // of the deterministic random starting point
  double start_fraction = 0.5;   // the start uses this fraction of the tightest limit
  double sample_rate = 1000;     // Hz, of the written trajectory (and of the control loop running it)
};

struct ExcitationResult {
  FourierTrajectory trajectory;
  double condition_number = 0;  // of W on the design grid
  int evaluations = 0;
  bool feasible = false;        // all limits met on the design grid
};

// Samples of one trajectory every dt from 0 to duration inclusive.
std::vector<JointSample> sample_trajectory(const FourierTrajectory& traj, double duration, double dt);
double condition_number(const Eigen::MatrixXd& W);

ExcitationResult design_excitation(const RobotModel& robot, const std::vector<JointLimits>& limits,
                                   const Eigen::VectorXd& nominal_pi, const ExcitationSettings& settings);

// max over the samples of each normalized constraint (<= 0 means met), in the order
// position above, position below, velocity, acceleration, effort (-1 if no effort limit) per joint.
Eigen::VectorXd limit_violations(const RobotModel& robot, const FourierTrajectory& traj,
                                 const std::vector<JointLimits>& limits, const Eigen::VectorXd& nominal_pi,
                                 int samples);

}  // namespace dynreg::ident
