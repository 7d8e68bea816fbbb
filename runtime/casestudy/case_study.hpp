#pragma once
// The case study of the paper (section 6) on any generated arm: a compliant plane, an unknown
// payload on the last link, cases (a), (b), (c), (d) = (c) started from identified parameters,
// and (e) = (c) without a force sensor (the momentum observer's estimate closes the force loop). The paper's is the first three joints of a
// COMAU SMART-3 6.12R (configs/smart3.yaml); configs/puma560.yaml and iiwa.yaml run the same
// task with a tool of fixed orientation (m = 6), the iiwa with its redundancy resolved.
// See docs/casestudy.md for the choices made where the paper is silent or ambiguous.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "case_config.hpp"
#include "control/rigid_body.hpp"
#include "control/task_point.hpp"

namespace dynreg::casestudy {

struct CaseParameters {
  VectorXd theta_nominal;  // θ without payload (robot file)
  VectorXd theta_true;     // θ with payload
  VectorXd pi_nominal, pi_true;
  control::TaskPoint task_point;  // g0 and the task point in link-n coordinates
};
// θ → π via the generated base_parameters, the payload placed with control/task_point.hpp.
// With the payload's centre at the task point, checks its gravity load: g(q, π_true) −
// g(q, π_nominal) = −m·J_vᵀ(q)·g0 at q_branch (std::runtime_error if not).
CaseParameters case_parameters(const control::Manipulator& arm, const CaseStudyConfig& cfg);

control::SegmentChain make_trajectory(const TrajectoryConfig& t);

// The initial configuration: x_d(0) by inverse kinematics from the seed q_branch.
VectorXd initial_configuration(const control::Manipulator& arm, const CaseStudyConfig& cfg);

// The controller settings of case 'a' .. 'e' (adaptation and Γ on in (c), (d), (e)); the posture
// target defaults to q0.
control::ControllerSettings controller_settings(const CaseStudyConfig& cfg, char id, const VectorXd& q0);

struct Summary {
  double contact_time_s = 0;
  double force_desired_N = 0;  // nᵀf_d after contact
  double force_peak_N = 0;
  double force_final_N = 0;
  double force_rms_error_sliding_N = 0;
  // |f̂ − f| RMS while in contact (‖f‖ above the contact threshold): the momentum observer's
  // estimate against the plane's force (the controller's f in case (e), the monitor's otherwise).
  double force_estimate_error_rms_N = 0;
  double z_error_max_sliding_m = 0;
  double z_error_final_m = 0;
  double orientation_error_max_sliding_rad = 0;  // m = 6 only (NaN otherwise)
  double param_error_norm_initial = 0;
  double param_error_norm_max = 0;
  double param_error_norm_final = 0;
  double wall_time_s = 0;
  // Context (also written to summary.json).
  double slide_start_s = 0, slide_end_s = 0;
};

struct CaseResult {
  char id = 'a';
  std::string robot;
  std::string description;
  control::RunResult run;
  Summary summary;
  VectorXd pi_true;
  VectorXd pi_hat0;  // the controller's starting estimate π̂(0)
  int substeps = 0;
  control::TaskKind task = control::TaskKind::Position;
};

// Runs case 'a' .. 'e' ((d): (c) from π̂(0) identified without payload; (e): (c) with the force
// loop closed on the momentum observer's f̂ instead of the sensor,
// identified_start.hpp). `faults` injects sensor faults (tests of issue 7); `plane_x0`
// optionally moves the true plane over time. progress(t, t_final) may be empty.
struct RunOptions {
  control::SensorFaults faults;
  std::function<Vector3d(double)> plane_x0;
  std::function<void(double, double)> progress;
  std::optional<int> substeps;  // overrides cfg.substeps
};
CaseResult run_case(const control::Manipulator& arm, const CaseStudyConfig& cfg, char id, const RunOptions& opt = {});

// Metrics of a run (contact time, force peak, ... as in summary.json). The sliding window is
// [start, end] of the slide segment.
Summary summarize(const control::RunResult& run, const CaseStudyConfig& cfg);

std::string case_description(char id);

}  // namespace dynreg::casestudy
