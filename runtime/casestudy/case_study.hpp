#pragma once
// The case study of the paper (section 6): the first three joints of a COMAU SMART-3 6.12R in
// contact with a compliant plane, cases (a), (b), (c). See docs/casestudy.md for the choices
// made where the paper is silent or ambiguous.
#include <optional>
#include <string>
#include <vector>

#include "control/closed_loop.hpp"
#include "control/rigid_body.hpp"

namespace dynreg::casestudy {

using control::CompliantPlane;
using control::ControlGains;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct PayloadConfig {
  double mass = 12.0;                                 // [kg]
  int link = 3;                                       // augmented link it belongs to
  // Its centre of mass relative to the origin of frame link−1, in frame-link axes: mounted at
  // the origin of frame 3 (the task point), which is (a3, d3 sin α3, d3 cos α3) = (a3, 0, 0).
  Vector3d com{0.80, 0.0, 0.0};
  Vector3d central_moments{0.0475, 0.0475, 0.015};    // about the centre, cylinder axis along z3
};

struct TrajectoryConfig {
  Vector3d start{0.90, 0.0, 0.0};
  Vector3d approach_to{1.0, 0.0, 0.0};  // the plane is believed at x = 1.0 m
  double approach_vmax = 0.12, approach_duration = 1.5;
  Vector3d slide_to{1.0, 0.0, 0.03};
  double slide_vmax = 0.10, slide_duration = 0.6;
  double lapse = 0.4;
  // "After a lapse of 0.4 s": counted from the end of the approach (AfterPrevious, default) or
  // from the force switch (AfterForceSwitch). See docs/casestudy.md.
  control::SegmentStart lapse_from = control::SegmentStart::AfterPrevious;
};

struct CaseStudyConfig {
  double Ts = 0.002;        // sampling time [s]
  double duration = 3.0;    // simulated time [s]
  int substeps = 8;         // RK4 steps per sampling period
  ControlGains gains;       // λ1, λ2, k_D, k̂ (adapt and Γ are set per case)
  VectorXd gamma_diagonal;  // Γ = diag(...) for case (c); size p
  CompliantPlane plane;     // the TRUE plane (n, x0 = 0.97 m, k)
  Vector3d f_commanded{30.0, 0.0, 0.0};
  double contact_threshold = 0.0;
  double max_condition = 100.0;  // cond(J) bound (2.3–2.5 along the case-study path)
  VectorXd q_branch;        // IK seed picking the elbow-up branch
  PayloadConfig payload;
  TrajectoryConfig trajectory;
  control::MonitorSettings monitor;
};

// The paper's values (and ours where it gives none), for the robot model `arm`.
CaseStudyConfig default_config(const control::Manipulator& arm);
// default_config overridden by a YAML file (examples/casestudy.yaml documents the keys).
// Throws std::runtime_error with the file name and the offending key on bad input; unknown
// keys are errors.
CaseStudyConfig load_config(const std::string& path, const control::Manipulator& arm);

struct CaseParameters {
  VectorXd theta_nominal;  // θ without payload (robot file)
  VectorXd theta_true;     // θ with payload
  VectorXd pi_nominal, pi_true;
};
// θ → π via the generated base_parameters. Checks that the payload sits at the task point:
// g(q, π_true) − g(q, π_nominal) = Jᵀ(q)·(0, 0, m·9.81) at q_branch (std::runtime_error if not).
CaseParameters case_parameters(const control::Manipulator& arm, const CaseStudyConfig& cfg);

control::SegmentChain make_trajectory(const TrajectoryConfig& t);

struct Summary {
  double contact_time_s = 0;
  double force_peak_N = 0;
  double force_final_N = 0;
  double force_rms_error_sliding_N = 0;
  double z_error_max_sliding_m = 0;
  double z_error_final_m = 0;
  double param_error_norm_initial = 0;
  double param_error_norm_max = 0;
  double param_error_norm_final = 0;
  double wall_time_s = 0;
  // Context (also written to summary.json).
  double slide_start_s = 0, slide_end_s = 0;
};

struct CaseResult {
  char id = 'a';
  std::string description;
  control::RunResult run;
  Summary summary;
  VectorXd pi_true;
  int substeps = 0;
};

// Runs case 'a', 'b' or 'c'. `faults` injects sensor faults (tests of issue 7); `plane_x0`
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
