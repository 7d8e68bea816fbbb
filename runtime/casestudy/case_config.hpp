#pragma once
// The configuration of dynreg-casestudy, and the ONE place where its defaults live: every
// member below is initialised with its default (the paper's section 6 where the paper gives a
// value, ours otherwise; docs/casestudy.md says which). The control library's own structs have
// no defaults. A YAML file (runtime/casestudy/configs/*.yaml) overrides any of them; without
// --config the executable uses configs/smart3.yaml, compiled in.
#include <optional>
#include <stdexcept>
#include <string>

#include "control/closed_loop.hpp"
#include "control/task_frame.hpp"

namespace dynreg::casestudy {

using control::CompliantPlane;
using control::ControlGains;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct PayloadConfig {
  double mass = 12.0;  // [kg], mounted on the last link
  // Its centre of mass relative to the task point x (the origin of the last frame), in the last
  // frame's axes. The runtime adds where x lies relative to the link's inertial reference point
  // (control/task_point.hpp), so the same value means the same place under either convention.
  Vector3d com{0.0, 0.0, 0.0};
  Vector3d central_moments{0.0475, 0.0475, 0.015};  // about the centre, last-frame axes [kg m²]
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

struct PostureConfig {  // n > m only (redundancy.hpp)
  double gain = 5.0;      // k_P [1/s]
  double damping = 20.0;  // k_N [1/s] (weighted by the inertia: redundancy.hpp)
  std::optional<VectorXd> target;  // q_P; default: the initial configuration
};

// Case (d): pi_hat(0) identified (identify/) from a simulated excitation run of the arm WITHOUT
// payload, with the noise of the identification benchmark (tests/identify/noise_floor.hpp: 0.2
// N m per joint on arms other than 6-DOF ones). Sized to run in about a second.
struct IdentificationConfig {
  // Joint limits of the excitation: q0 ± position_half_range (q0 the case's initial
  // configuration), and the same velocity and acceleration bound on every joint (SMART-3's in
  // examples/identify/smart3.yaml for joints 1 and 2).
  double position_half_range = 0.8;  // rad (m)
  double velocity = 1.5;             // rad/s (m/s)
  double acceleration = 4.0;         // rad/s² (m/s²)
  int harmonics = 4;
  double base_frequency = 0.2;       // Hz: period 5 s
  int samples_per_period = 100;      // of the design grid
  int max_evaluations = 1000;        // COBYLA
  int periods = 2;                   // the log covers this many periods (1 kHz)
  double torque_noise_sigma = 0.2;   // N m (N), every joint
  unsigned excitation_seed = 1, noise_seed = 7;
};

struct CaseStudyConfig {
  // A robot linked into the case study (robot_registry.hpp), by name; in a file also a robot
  // file (e.g. ../../../robots/puma560.yaml) whose name is that of a linked robot.
  std::string robot = "smart3";
  control::TaskKind task = control::TaskKind::Position;
  double Ts = 0.002;         // sampling time [s]
  double duration = 3.0;     // simulated time [s]
  int substeps = 8;          // RK4 steps per sampling period
  double max_condition = 100.0;  // cond(J) bound (2.3–2.5 along the SMART-3 path)
  VectorXd q_branch;         // IK seed of the initial configuration; default zeros
  // λ1, λ2, k_D, k_D,o, k̂ (adaptation and Γ are set per case).
  ControlGains gains{200.0, 0.15, 400.0, 1.0, 1e5, control::Adaptation::Off, {}, false};
  // Γ = gamma_scale·diag(ρ_i/b_i²) derived from how each base parameter enters B at the initial
  // configuration (case_config.cpp, derived_gamma), unless `gamma_diagonal` is given.
  double gamma_scale = 10.0;
  VectorXd gamma_diagonal;   // Γ's diagonal (size p); filled from gamma_scale when not given
  CompliantPlane plane{Vector3d(1, 0, 0), Vector3d(0.97, 0, 0), 1e5};  // the TRUE plane
  Vector3d f_commanded{30.0, 0.0, 0.0};
  double contact_threshold = 0.0;
  // Case (e): the contact threshold on the observer's estimate, above its error on free motion
  // (the simulated sensor reads exactly 0 there, the estimate does not).
  double estimate_threshold = 1.0;
  PayloadConfig payload;
  TrajectoryConfig trajectory;
  PostureConfig posture;
  IdentificationConfig identification;
  // Supervision (issue 7); the normal is the plane's (its orientation is known, section 6).
  control::MonitorSettings monitor{true, Vector3d(1, 0, 0), 100.0, 60.0, 0.02};
  std::string source = "(built-in)";  // the file it was read from
};

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The configuration read from a YAML file: defaults above, overridden by the file's keys.
// Throws ConfigError "file:line:column: key: what is wrong" on bad input (unknown keys, wrong
// types or sizes, an unknown robot, values out of range).
CaseStudyConfig load_config(const std::string& path);
// The same from YAML text (`name` stands for the file in messages).
CaseStudyConfig load_config_text(const std::string& text, const std::string& name);
// configs/smart3.yaml as compiled in: the configuration without --config.
CaseStudyConfig default_config();

}  // namespace dynreg::casestudy
