#include "case_config.hpp"

#include "checked_yaml.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "robot_registry.hpp"

namespace dynreg::casestudy {

namespace {

using control::Manipulator;
using control::SegmentStart;
namespace fs = std::filesystem;

// Reads one YAML document; every error names file:line:column and the dotted key. Positions and
// the check of a mapping's keys are the checked-YAML core's (common/yaml), which the robot files'
// reader uses too.
class Reader {
 public:
  explicit Reader(std::string file) : source_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
    throw ConfigError(fmt::format("{}: {}: {}", source_.at(at).str(), key, why));
  }
  // The mapping `node` may hold only `allowed` keys, each once.
  void keys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where) const {
    const std::string here = where.empty() ? "(top level)" : where;
    if (!node.IsMap()) fail(node, here, "expected a mapping");
    const yaml::Source::KeyProblem k = source_.key_problem(node, {}, std::vector<std::string>(allowed.begin(), allowed.end()));
    const std::string key = where.empty() ? k.key : where + "." + k.key;
    switch (k.kind) {
      case yaml::Source::KeyProblem::none:
      case yaml::Source::KeyProblem::missing: return;  // nothing is required
      case yaml::Source::KeyProblem::not_a_name: fail(k.node, here, "keys must be plain names");
      case yaml::Source::KeyProblem::unknown:
        fail(k.node, key, "unknown key" + (k.nearest.empty() ? std::string() : " (did you mean '" + k.nearest + "'?)"));
      case yaml::Source::KeyProblem::duplicate: fail(k.node, key, "duplicate key");
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, fmt::format("expected a number, not '{}'", n.Scalar()));
    }
    if (!std::isfinite(v)) fail(n, key, "not finite");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(n, key, fmt::format("must be positive (is {})", v));
    return v;
  }
  double non_negative(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v >= 0.0)) fail(n, key, fmt::format("must be >= 0 (is {})", v));
    return v;
  }
  int count(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v != std::floor(v) || v < 1 || v > 1e6) fail(n, key, "expected a positive integer");
    return int(v);
  }
  bool flag(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }
  VectorXd vector(const YAML::Node& n, int size, const std::string& key) const {
    if (!n.IsSequence() || int(n.size()) != size) fail(n, key, fmt::format("expected a list of {} numbers", size));
    VectorXd v(size);
    for (int i = 0; i < size; ++i) v(i) = number(n[i], fmt::format("{}[{}]", key, i));
    return v;
  }
  Vector3d vec3(const YAML::Node& n, const std::string& key) const { return vector(n, 3, key); }

 private:
  yaml::Source source_;
};

void read_gains(const Reader& R, const YAML::Node& g, CaseStudyConfig& c, int p, YAML::Node& gamma_node) {
  R.keys(g, {"lambda1", "lambda2", "kD", "kD_orientation", "stiffness_estimate", "gamma", "allow_unstable_gains"}, "gains");
  if (g["lambda1"]) c.gains.lambda1 = R.positive(g["lambda1"], "gains.lambda1");
  if (g["lambda2"]) c.gains.lambda2 = R.positive(g["lambda2"], "gains.lambda2");
  if (g["kD"]) c.gains.kD = R.positive(g["kD"], "gains.kD");
  if (g["kD_orientation"]) c.gains.kD_orientation = R.positive(g["kD_orientation"], "gains.kD_orientation");
  if (g["stiffness_estimate"]) c.gains.k_hat = R.positive(g["stiffness_estimate"], "gains.stiffness_estimate");
  if (g["allow_unstable_gains"]) c.gains.allow_unstable = R.flag(g["allow_unstable_gains"], "gains.allow_unstable_gains");
  if (const auto gm = g["gamma"]) {
    gamma_node = gm;
    if (gm.IsScalar()) c.gamma_scale = R.positive(gm, "gains.gamma");
    else c.gamma_diagonal = R.vector(gm, p, "gains.gamma");
  }
}

void read_trajectory(const Reader& R, const YAML::Node& t, TrajectoryConfig& T) {
  R.keys(t, {"start", "approach", "slide"}, "trajectory");
  if (t["start"]) T.start = R.vec3(t["start"], "trajectory.start");
  if (const auto a = t["approach"]) {
    R.keys(a, {"to", "v_max", "duration"}, "trajectory.approach");
    if (a["to"]) T.approach_to = R.vec3(a["to"], "trajectory.approach.to");
    if (a["v_max"]) T.approach_vmax = R.positive(a["v_max"], "trajectory.approach.v_max");
    if (a["duration"]) T.approach_duration = R.positive(a["duration"], "trajectory.approach.duration");
  }
  if (const auto s = t["slide"]) {
    R.keys(s, {"to", "v_max", "duration", "lapse", "lapse_from"}, "trajectory.slide");
    if (s["to"]) T.slide_to = R.vec3(s["to"], "trajectory.slide.to");
    if (s["v_max"]) T.slide_vmax = R.positive(s["v_max"], "trajectory.slide.v_max");
    if (s["duration"]) T.slide_duration = R.positive(s["duration"], "trajectory.slide.duration");
    if (s["lapse"]) T.lapse = R.non_negative(s["lapse"], "trajectory.slide.lapse");
    if (s["lapse_from"]) {
      const std::string v = R.text(s["lapse_from"], "trajectory.slide.lapse_from");
      if (v == "approach_end") T.lapse_from = SegmentStart::AfterPrevious;
      else if (v == "force_switch") T.lapse_from = SegmentStart::AfterForceSwitch;
      else R.fail(s["lapse_from"], "trajectory.slide.lapse_from", "expected approach_end or force_switch");
    }
  }
}

void read_identification(const Reader& R, const YAML::Node& d, IdentificationConfig& I) {
  R.keys(d, {"position_half_range", "velocity", "acceleration", "harmonics", "base_frequency", "samples_per_period",
             "max_evaluations", "periods", "torque_noise_sigma", "excitation_seed", "noise_seed"},
         "identification");
  const std::string k = "identification.";
  if (d["position_half_range"]) I.position_half_range = R.positive(d["position_half_range"], k + "position_half_range");
  if (d["velocity"]) I.velocity = R.positive(d["velocity"], k + "velocity");
  if (d["acceleration"]) I.acceleration = R.positive(d["acceleration"], k + "acceleration");
  if (d["harmonics"]) I.harmonics = R.count(d["harmonics"], k + "harmonics");
  if (d["base_frequency"]) I.base_frequency = R.positive(d["base_frequency"], k + "base_frequency");
  if (d["samples_per_period"]) I.samples_per_period = R.count(d["samples_per_period"], k + "samples_per_period");
  if (d["max_evaluations"]) I.max_evaluations = R.count(d["max_evaluations"], k + "max_evaluations");
  if (d["periods"]) I.periods = R.count(d["periods"], k + "periods");
  if (d["torque_noise_sigma"]) I.torque_noise_sigma = R.non_negative(d["torque_noise_sigma"], k + "torque_noise_sigma");
  if (d["excitation_seed"]) I.excitation_seed = unsigned(R.count(d["excitation_seed"], k + "excitation_seed"));
  if (d["noise_seed"]) I.noise_seed = unsigned(R.count(d["noise_seed"], k + "noise_seed"));
}

void read_rest(const Reader& R, const YAML::Node& root, CaseStudyConfig& c, int n) {
  if (root["sampling_time"]) c.Ts = R.positive(root["sampling_time"], "sampling_time");
  if (root["duration"]) c.duration = R.positive(root["duration"], "duration");
  if (root["substeps"]) c.substeps = R.count(root["substeps"], "substeps");
  if (root["max_condition"]) c.max_condition = R.number(root["max_condition"], "max_condition");
  if (root["max_condition"] && !(c.max_condition > 1.0)) R.fail(root["max_condition"], "max_condition", "must exceed 1");
  if (root["initial_branch"]) c.q_branch = R.vector(root["initial_branch"], n, "initial_branch");
  if (const auto p = root["plane"]) {
    R.keys(p, {"normal", "x0", "stiffness"}, "plane");
    if (p["normal"]) {
      c.plane.n = R.vec3(p["normal"], "plane.normal");
      if (std::abs(c.plane.n.norm() - 1.0) > 1e-12) R.fail(p["normal"], "plane.normal", "must be a unit vector");
    }
    if (p["x0"]) c.plane.x0 = R.vec3(p["x0"], "plane.x0");
    if (p["stiffness"]) c.plane.k = R.positive(p["stiffness"], "plane.stiffness");
  }
  if (const auto f = root["force_setpoint"]) {
    R.keys(f, {"value", "contact_threshold", "estimate_threshold"}, "force_setpoint");
    if (f["value"]) c.f_commanded = R.vec3(f["value"], "force_setpoint.value");
    if (f["contact_threshold"]) c.contact_threshold = R.non_negative(f["contact_threshold"], "force_setpoint.contact_threshold");
    if (f["estimate_threshold"]) c.estimate_threshold = R.positive(f["estimate_threshold"], "force_setpoint.estimate_threshold");
  }
  if (const auto t = root["trajectory"]) read_trajectory(R, t, c.trajectory);
  if (const auto p = root["payload"]) {
    R.keys(p, {"mass", "com", "central_moments"}, "payload");
    if (p["mass"]) c.payload.mass = R.positive(p["mass"], "payload.mass");
    if (p["com"]) c.payload.com = R.vec3(p["com"], "payload.com");
    if (p["central_moments"]) c.payload.central_moments = R.vec3(p["central_moments"], "payload.central_moments");
  }
  if (const auto p = root["posture"]) {
    R.keys(p, {"gain", "damping", "target"}, "posture");
    if (p["gain"]) c.posture.gain = R.non_negative(p["gain"], "posture.gain");
    if (p["damping"]) c.posture.damping = R.non_negative(p["damping"], "posture.damping");
    if (p["target"]) c.posture.target = R.vector(p["target"], n, "posture.target");
  }
  if (const auto d = root["identification"]) {
    read_identification(R, d, c.identification);
  }
  if (const auto m = root["monitor"]) {
    R.keys(m, {"enabled", "observer_gain", "stuck_force", "stuck_time"}, "monitor");
    if (m["enabled"]) c.monitor.enabled = R.flag(m["enabled"], "monitor.enabled");
    if (m["observer_gain"]) c.monitor.observer_gain = R.positive(m["observer_gain"], "monitor.observer_gain");
    if (m["stuck_force"]) c.monitor.stuck_force = R.positive(m["stuck_force"], "monitor.stuck_force");
    if (m["stuck_time"]) c.monitor.stuck_time = R.positive(m["stuck_time"], "monitor.stuck_time");
  }
}

// Γ's diagonal from the robot's base parameters and how they enter B(q, π) (linear in π, so
// S_i = ∂B/∂π_i = B(q, e_i)), at q0 and at q0 with each joint in turn moved by 0.5 rad (one
// pose can hide a parameter by symmetry): Γ_ii = gamma_scale·ρ_i/b_i², with
//   b_i = max(1, max |S_i|)   (π_i scaled into B, e.g. a rotor inertia by k_r²: the law is
//                              uniform in the scaled inertia),
//   ρ_i = sqrt(B_jj B_ll)/max_k B_kk at q0 with the nominal π, (j, l) the entry of S_i that is
//         the largest share of the inertia it adds to, max |S_i,jl|/sqrt(B_jj B_ll) (ρ_i = 1 for
//         a parameter of gravity only): the adaptation loop of π_i has a frequency of order
//         sqrt(Γ_ii |Y_i|²/B), so a parameter of a light link (a wrist) gets a gain in
//         proportion to the inertia it acts on, not one too fast for T_s.
VectorXd derived_gamma(const Manipulator& arm, const VectorXd& q0, double scale) {
  const int p = arm.num_base(), n = arm.dof();
  const VectorXd B_nominal = arm.mass_matrix(q0, arm.base_parameters(arm.nominal_standard_parameters())).diagonal();
  const VectorXd inv_sqrt = B_nominal.cwiseSqrt().cwiseInverse();
  VectorXd d(p);
  for (int i = 0; i < p; ++i) {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
    for (int pose = 0; pose <= n; ++pose) {
      const VectorXd q = pose == 0 ? q0 : VectorXd(q0 + 0.5 * VectorXd::Unit(n, pose - 1));
      S = S.cwiseMax(arm.mass_matrix(q, VectorXd::Unit(p, i)).cwiseAbs());
    }
    int j = 0, l = 0;
    const double share = (inv_sqrt.asDiagonal() * S * inv_sqrt.asDiagonal()).maxCoeff(&j, &l);
    const double b = std::max(1.0, S.maxCoeff());
    const double rho = share > 0.0 ? std::sqrt(B_nominal(j) * B_nominal(l)) / B_nominal.maxCoeff() : 1.0;
    d(i) = scale * rho / (b * b);
  }
  return d;
}

// `robot:` names a linked robot, or a robot file (robots/<arm>.yaml, relative to the
// configuration's directory) whose `name` is that of a linked robot.
std::string robot_name(const Reader& R, const YAML::Node& node, const std::string& file) {
  const std::string v = R.text(node, "robot");
  const fs::path p(v);
  if (p.extension() != ".yaml" && p.extension() != ".yml") return v;
  const fs::path path = p.is_absolute() ? p : fs::path(file).parent_path() / p;
  try {
    const YAML::Node robot = YAML::LoadFile(path.string());
    if (robot["name"] && robot["name"].IsScalar()) return robot["name"].Scalar();
  } catch (const YAML::Exception& e) {
    R.fail(node, "robot", fmt::format("cannot read robot file {}: {}", path.string(), e.what()));
  }
  R.fail(node, "robot", fmt::format("robot file {} has no name", path.string()));
}

// The configuration from a parsed document: defaults, then the document's keys, then the
// defaults that depend on the robot (q_branch, Γ).
CaseStudyConfig read_config(const Reader& R, const YAML::Node& root, const std::string& file) {
  CaseStudyConfig c;
  c.source = file;
  R.keys(root, {"robot", "task", "sampling_time", "duration", "substeps", "gains", "plane", "force_setpoint", "trajectory",
                "payload", "posture", "initial_branch", "max_condition", "monitor", "identification"},
         "");
  if (root["robot"]) c.robot = robot_name(R, root["robot"], file);
  const RobotModel* model = nullptr;
  try {
    model = &robot_model(c.robot);
  } catch (const std::invalid_argument& e) {
    R.fail(root["robot"], "robot", e.what());
  }
  const Manipulator arm(*model);
  if (const auto t = root["task"]) {
    const std::string v = R.text(t, "task");
    if (v == "position") c.task = control::TaskKind::Position;
    else if (v == "position_orientation") c.task = control::TaskKind::PositionOrientation;
    else R.fail(t, "task", "expected position or position_orientation");
    if (control::task_dimension(c.task) > arm.dof()) {
      R.fail(t, "task", fmt::format("a task of dimension {} needs at least as many joints; {} has {}",
                                    control::task_dimension(c.task), c.robot, arm.dof()));
    }
  }
  YAML::Node gamma_node;
  if (const auto g = root["gains"]) read_gains(R, g, c, arm.num_base(), gamma_node);
  read_rest(R, root, c, arm.dof());
  if (c.q_branch.size() == 0) c.q_branch = VectorXd::Zero(arm.dof());
  if (c.gamma_diagonal.size() == 0) {
    VectorXd q0;
    try {
      q0 = arm.inverse_kinematics(c.trajectory.start, c.q_branch);
    } catch (const std::exception& e) {
      R.fail(root["trajectory"] ? root["trajectory"] : root, "trajectory.start", e.what());
    }
    c.gamma_diagonal = derived_gamma(arm, q0, c.gamma_scale);
  }
  if ((c.gamma_diagonal.array() <= 0.0).any()) R.fail(gamma_node, "gains.gamma", "every entry must be positive");
  return c;
}

}  // namespace

CaseStudyConfig load_config_text(const std::string& text, const std::string& file) {
  const Reader R(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}:{}:{}: not valid YAML: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  return read_config(R, root, file);
}

CaseStudyConfig load_config(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw ConfigError(fmt::format("{}: cannot read configuration file", path));
  std::stringstream ss;
  ss << is.rdbuf();
  return load_config_text(ss.str(), path);
}

}  // namespace dynreg::casestudy
