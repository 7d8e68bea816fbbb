#pragma once
// Simulated data for identification: the arm tracks a desired trajectory in free motion, and the
// log records what an encoder and a torque sensor would.
//
//   plant:       B(q) qdd = tau - C(q, qd) qd - g(q) - f(qd),   f = friction columns of Y_id times pi
//                (RobotModel's B, C, g at the true pi), RK4 with `substeps` steps a period
//   controller:  tau = B(q) (qdd_d + K_d (qd_d - qd) + K_p (q_d - q)) + C qd + g + f(qd_d),
//                computed torque on the true model with friction compensated on the desired
//                velocity (not the measured one, whose Coulomb sign chatters at reversals),
//                evaluated continuously (at every RK4 stage, the desired state interpolated
//                linearly between its samples), so the torque logged at t_k is the one acting at
//                t_k (a zero-order hold would shift the torque half a sample against the motion)
//   log:         q_k rounded to the encoder step, tau_k + N(0, sigma_j^2) (seeded, reproducible)
#include "csv_log.hpp"
#include "fourier.hpp"
#include "regressor_stack.hpp"

#include <vector>

namespace dynreg::ident {

struct SimulationSettings {
  int substeps = 4;
  double natural_frequency = 20;        // rad/s of the tracking error dynamics: K_p = w^2, K_d = 2 w
  double encoder_step = 2 * M_PI / (1 << 18);  // rad (m): an 18-bit absolute encoder at the joint
  Eigen::VectorXd torque_noise_sigma;   // N m (N) per joint; empty: no noise
  unsigned seed = 7;
};

// desired[k] at t = k dt. The log has t, q, tau.
JointLog simulate_tracking(const RobotModel& robot, const ParameterRoles& roles, const Eigen::VectorXd& pi_true,
                           const std::vector<JointSample>& desired, double dt, const SimulationSettings& settings);

// Writes a log (t, q1..qn, [qd.., qdd..], tau1..taun) with 17 significant digits; to a temporary
// name first, renamed into place, so a reader never sees half a file.
void write_joint_log(const std::string& path, const JointLog& log);
// Writes t, q, qd, qdd of a trajectory the same way.
void write_trajectory(const std::string& path, const std::vector<JointSample>& samples, double dt);
// Reads one back (t, q, qd, qdd columns).
std::vector<JointSample> read_trajectory(const std::string& path, int dof, double* dt);

}  // namespace dynreg::ident
