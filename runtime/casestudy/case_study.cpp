#include "case_study.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace dynreg::casestudy {

using control::Manipulator;
using control::SegmentStart;

CaseStudyConfig default_config(const Manipulator& arm) {
  CaseStudyConfig c;
  c.gains.lambda1 = 200.0;  // [1/s]
  c.gains.lambda2 = 0.15;   // [1/kg]
  c.gains.kD = 400.0;       // [kg/s]
  c.gains.k_hat = 1e5;      // [N/m]
  // Γ of eq. (36): not given by the paper; our choice, justified in docs/casestudy.md.
  // Γ = γ·diag(1, ..., 1, 1/kr3⁴), γ = 10: π16 = I_m3 enters Y only through kr3·(σ̇2 + kr3·σ̇3),
  // so the law is uniform in the reflected rotor inertia kr3²·I_m3 (kr3 = 60, robots/smart3.yaml).
  c.gamma_diagonal = VectorXd::Constant(arm.num_base(), 10.0);
  if (arm.num_base() == 16) c.gamma_diagonal(15) = 10.0 / (60.0 * 60.0 * 60.0 * 60.0);
  c.plane.n = Vector3d(1, 0, 0);
  c.plane.x0 = Vector3d(0.97, 0, 0);
  c.plane.k = 1e5;
  c.q_branch = VectorXd::Zero(arm.dof());
  if (arm.dof() == 3) c.q_branch << 0.0, -1.0, 1.8;  // elbow up: q2 < 0 raises the elbow
  return c;
}

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& why) {
  throw std::runtime_error(fmt::format("{}: {}: {}", file, key, why));
}

void check_keys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& file,
                const std::string& where) {
  if (!node.IsMap()) fail(file, where, "expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) fail(file, where.empty() ? key : where + "." + key, "unknown key");
  }
}

double get_double(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(file, key, "not finite");
    return v;
  } catch (const YAML::Exception&) {
    fail(file, key, "expected a number");
  }
}

Vector3d get_vec3(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3) fail(file, key, "expected a list of 3 numbers");
  return {get_double(n[0], file, key), get_double(n[1], file, key), get_double(n[2], file, key)};
}

VectorXd get_vec(const YAML::Node& n, int size, const std::string& file, const std::string& key) {
  if (!n.IsSequence() || int(n.size()) != size) fail(file, key, fmt::format("expected a list of {} numbers", size));
  VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = get_double(n[i], file, key);
  return v;
}

}  // namespace

CaseStudyConfig load_config(const std::string& file, const Manipulator& arm) {
  CaseStudyConfig c = default_config(arm);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read configuration: {}", file, e.what()));
  }
  if (root.IsNull()) return c;
  check_keys(root, {"sampling_time", "duration", "substeps", "gains", "plane", "force_setpoint", "trajectory",
                    "payload", "initial_branch", "max_condition", "monitor"},
             file, "");
  if (root["sampling_time"]) c.Ts = get_double(root["sampling_time"], file, "sampling_time");
  if (root["duration"]) c.duration = get_double(root["duration"], file, "duration");
  if (root["substeps"]) c.substeps = int(get_double(root["substeps"], file, "substeps"));
  if (root["max_condition"]) c.max_condition = get_double(root["max_condition"], file, "max_condition");
  if (root["initial_branch"]) c.q_branch = get_vec(root["initial_branch"], arm.dof(), file, "initial_branch");
  if (const auto g = root["gains"]) {
    check_keys(g, {"lambda1", "lambda2", "kD", "stiffness_estimate", "gamma", "allow_unstable_gains"}, file, "gains");
    if (g["lambda1"]) c.gains.lambda1 = get_double(g["lambda1"], file, "gains.lambda1");
    if (g["lambda2"]) c.gains.lambda2 = get_double(g["lambda2"], file, "gains.lambda2");
    if (g["kD"]) c.gains.kD = get_double(g["kD"], file, "gains.kD");
    if (g["stiffness_estimate"]) c.gains.k_hat = get_double(g["stiffness_estimate"], file, "gains.stiffness_estimate");
    if (g["allow_unstable_gains"]) c.gains.allow_unstable = g["allow_unstable_gains"].as<bool>();
    if (const auto gm = g["gamma"]) {
      if (gm.IsScalar()) c.gamma_diagonal = VectorXd::Constant(arm.num_base(), get_double(gm, file, "gains.gamma"));
      else c.gamma_diagonal = get_vec(gm, arm.num_base(), file, "gains.gamma");
    }
  }
  if (const auto p = root["plane"]) {
    check_keys(p, {"normal", "x0", "stiffness"}, file, "plane");
    if (p["normal"]) c.plane.n = get_vec3(p["normal"], file, "plane.normal");
    if (p["x0"]) c.plane.x0 = get_vec3(p["x0"], file, "plane.x0");
    if (p["stiffness"]) c.plane.k = get_double(p["stiffness"], file, "plane.stiffness");
  }
  if (const auto f = root["force_setpoint"]) {
    check_keys(f, {"value", "contact_threshold"}, file, "force_setpoint");
    if (f["value"]) c.f_commanded = get_vec3(f["value"], file, "force_setpoint.value");
    if (f["contact_threshold"]) c.contact_threshold = get_double(f["contact_threshold"], file, "force_setpoint.contact_threshold");
  }
  if (const auto t = root["trajectory"]) {
    check_keys(t, {"start", "approach", "slide"}, file, "trajectory");
    auto& T = c.trajectory;
    if (t["start"]) T.start = get_vec3(t["start"], file, "trajectory.start");
    if (const auto a = t["approach"]) {
      check_keys(a, {"to", "v_max", "duration"}, file, "trajectory.approach");
      if (a["to"]) T.approach_to = get_vec3(a["to"], file, "trajectory.approach.to");
      if (a["v_max"]) T.approach_vmax = get_double(a["v_max"], file, "trajectory.approach.v_max");
      if (a["duration"]) T.approach_duration = get_double(a["duration"], file, "trajectory.approach.duration");
    }
    if (const auto s = t["slide"]) {
      check_keys(s, {"to", "v_max", "duration", "lapse", "lapse_from"}, file, "trajectory.slide");
      if (s["to"]) T.slide_to = get_vec3(s["to"], file, "trajectory.slide.to");
      if (s["v_max"]) T.slide_vmax = get_double(s["v_max"], file, "trajectory.slide.v_max");
      if (s["duration"]) T.slide_duration = get_double(s["duration"], file, "trajectory.slide.duration");
      if (s["lapse"]) T.lapse = get_double(s["lapse"], file, "trajectory.slide.lapse");
      if (s["lapse_from"]) {
        const std::string v = s["lapse_from"].as<std::string>();
        if (v == "approach_end") T.lapse_from = SegmentStart::AfterPrevious;
        else if (v == "force_switch") T.lapse_from = SegmentStart::AfterForceSwitch;
        else fail(file, "trajectory.slide.lapse_from", "expected approach_end or force_switch");
      }
    }
  }
  if (const auto p = root["payload"]) {
    check_keys(p, {"mass", "link", "com", "central_moments"}, file, "payload");
    if (p["mass"]) c.payload.mass = get_double(p["mass"], file, "payload.mass");
    if (p["link"]) c.payload.link = int(get_double(p["link"], file, "payload.link"));
    if (p["com"]) c.payload.com = get_vec3(p["com"], file, "payload.com");
    if (p["central_moments"]) c.payload.central_moments = get_vec3(p["central_moments"], file, "payload.central_moments");
  }
  if (const auto m = root["monitor"]) {
    check_keys(m, {"enabled", "observer_gain", "stuck_force", "stuck_time"}, file, "monitor");
    if (m["enabled"]) c.monitor.enabled = m["enabled"].as<bool>();
    if (m["observer_gain"]) c.monitor.observer_gain = get_double(m["observer_gain"], file, "monitor.observer_gain");
    if (m["stuck_force"]) c.monitor.stuck_force = get_double(m["stuck_force"], file, "monitor.stuck_force");
    if (m["stuck_time"]) c.monitor.stuck_time = get_double(m["stuck_time"], file, "monitor.stuck_time");
  }
  if (!(c.Ts > 0) || !(c.duration > 0) || c.substeps < 1) fail(file, "sampling_time/duration/substeps", "must be positive");
  return c;
}

CaseParameters case_parameters(const Manipulator& arm, const CaseStudyConfig& cfg) {
  CaseParameters p;
  p.theta_nominal = arm.nominal_standard_parameters();
  const auto& pl = cfg.payload;
  const control::StandardParameters body = control::rigid_body_parameters(
      pl.mass, pl.com, control::diagonal_inertia(pl.central_moments.x(), pl.central_moments.y(), pl.central_moments.z()));
  p.theta_true = control::add_to_link(p.theta_nominal, pl.link, body);
  p.pi_nominal = arm.base_parameters(p.theta_nominal);
  p.pi_true = arm.base_parameters(p.theta_true);
  // The payload is meant to sit at the task point: its gravity load must be Jᵀ (0, 0, m g).
  const VectorXd& q = cfg.q_branch;
  const VectorXd dg = arm.gravity(q, p.pi_true) - arm.gravity(q, p.pi_nominal);
  const VectorXd expected = arm.jacobian(q).transpose() * Vector3d(0, 0, pl.mass * 9.81);
  if ((dg - expected).norm() > 1e-6 * (1.0 + expected.norm())) {
    throw std::runtime_error(fmt::format(
        "payload.com = ({}, {}, {}) does not put the payload at the task point of the model {}: its gravity load "
        "differs from J^T (0, 0, m g) by {:.3g} N m (check a3 of the robot file)",
        pl.com.x(), pl.com.y(), pl.com.z(), arm.name(), (dg - expected).norm()));
  }
  return p;
}

control::SegmentChain make_trajectory(const TrajectoryConfig& t) {
  control::SegmentChain chain(t.start);
  chain.append_from_duration(t.approach_to, t.approach_duration, t.approach_vmax, SegmentStart::AfterPrevious, 0.0);
  chain.append_from_duration(t.slide_to, t.slide_duration, t.slide_vmax, t.lapse_from, t.lapse);
  return chain;
}

std::string case_description(char id) {
  switch (id) {
    case 'a': return "(a) no adaptation, payload compensated";
    case 'b': return "(b) no adaptation, payload not compensated";
    case 'c': return "(c) payload not compensated, adaptive law (36)";
  }
  throw std::invalid_argument(fmt::format("unknown case '{}': expected a, b or c", id));
}

CaseResult run_case(const Manipulator& arm, const CaseStudyConfig& cfg, char id, const RunOptions& opt) {
  CaseResult out;
  out.id = id;
  out.description = case_description(id);
  const CaseParameters P = case_parameters(arm, cfg);
  out.pi_true = P.pi_true;

  control::ControllerSettings cs;
  cs.gains = cfg.gains;
  cs.gains.adapt = (id == 'c');
  if (cs.gains.adapt) cs.gains.Gamma = cfg.gamma_diagonal.asDiagonal();
  cs.Ts = cfg.Ts;
  cs.f_commanded = cfg.f_commanded;
  cs.contact_threshold = cfg.contact_threshold;
  cs.max_condition = cfg.max_condition;
  const VectorXd theta_hat0 = (id == 'a') ? P.pi_true : P.pi_nominal;
  control::ForcePositionController ctrl(arm, make_trajectory(cfg.trajectory), cs, theta_hat0);

  out.substeps = opt.substeps.value_or(cfg.substeps);
  control::ContactSimulator sim(arm, P.pi_true, cfg.plane, out.substeps);
  if (opt.plane_x0) sim.set_plane_motion(opt.plane_x0);
  const VectorXd q0 = arm.inverse_kinematics(cfg.trajectory.start, cfg.q_branch);
  sim.reset({q0, VectorXd::Zero(arm.dof())});

  control::ClosedLoopSettings ls;
  ls.t_final = cfg.duration;
  ls.faults = opt.faults;
  ls.monitor = cfg.monitor;
  ls.monitor.normal = cfg.plane.n;  // the orientation of the surface is known (section 6)
  ls.progress = opt.progress;
  out.run = control::run_closed_loop(ctrl, sim, ls);
  out.summary = summarize(out.run, cfg);
  return out;
}

Summary summarize(const control::RunResult& run, const CaseStudyConfig& cfg) {
  Summary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.wall_time_s = run.wall_time_s;
  if (run.samples.empty()) {
    s.contact_time_s = s.force_peak_N = s.force_final_N = s.force_rms_error_sliding_N = nan;
    s.z_error_max_sliding_m = s.z_error_final_m = s.param_error_norm_initial = nan;
    s.param_error_norm_max = s.param_error_norm_final = s.slide_start_s = s.slide_end_s = nan;
    return s;
  }
  const Vector3d& n = cfg.plane.n;
  std::optional<double> t_contact;
  for (const auto& smp : run.samples) {
    if (smp.step.f.norm() > cfg.contact_threshold) {
      t_contact = smp.step.t;
      break;
    }
  }
  s.contact_time_s = t_contact.value_or(nan);
  const control::SegmentChain chain = make_trajectory(cfg.trajectory);
  const auto t0 = chain.start_time(1, t_contact), t1 = chain.end_time(1, t_contact);
  s.slide_start_s = t0.value_or(nan);
  s.slide_end_s = t1.value_or(nan);
  s.force_peak_N = -std::numeric_limits<double>::infinity();
  s.param_error_norm_max = 0;
  double sq = 0;
  int count = 0;
  s.z_error_max_sliding_m = 0;
  for (const auto& smp : run.samples) {
    const auto& st = smp.step;
    const double fn = n.dot(st.f);
    s.force_peak_N = std::max(s.force_peak_N, fn);
    s.param_error_norm_max = std::max(s.param_error_norm_max, smp.param_error_norm);
    if (t0 && t1 && st.t >= *t0 - 1e-9 && st.t <= *t1 + 1e-9) {
      const double ef = fn - n.dot(st.fd);
      sq += ef * ef;
      ++count;
      s.z_error_max_sliding_m = std::max(s.z_error_max_sliding_m, std::abs(st.x.z() - st.desired.x.z()));
    }
  }
  s.force_rms_error_sliding_N = count ? std::sqrt(sq / count) : nan;
  if (!count) s.z_error_max_sliding_m = nan;
  const auto& last = run.samples.back();
  s.force_final_N = n.dot(last.step.f);
  s.z_error_final_m = last.step.x.z() - last.step.desired.x.z();
  s.param_error_norm_initial = run.samples.front().param_error_norm;
  s.param_error_norm_final = last.param_error_norm;
  return s;
}

}  // namespace dynreg::casestudy
