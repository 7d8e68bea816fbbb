#include "case_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/task_point.hpp"
#include "identified_start.hpp"

namespace dynreg::casestudy {

using control::Manipulator;
using control::SegmentStart;

CaseParameters case_parameters(const Manipulator& arm, const CaseStudyConfig& cfg) {
  CaseParameters p;
  p.task_point = control::identify_task_point(arm);
  p.theta_nominal = arm.nominal_standard_parameters();
  const auto& pl = cfg.payload;
  const control::StandardParameters body = control::rigid_body_parameters(
      pl.mass, p.task_point.offset + pl.com,
      control::diagonal_inertia(pl.central_moments.x(), pl.central_moments.y(), pl.central_moments.z()));
  p.theta_true = control::add_to_link(p.theta_nominal, arm.dof(), body);
  p.pi_nominal = arm.base_parameters(p.theta_nominal);
  p.pi_true = arm.base_parameters(p.theta_true);
  if (pl.com.norm() > 0.0) return p;  // off the task point: its place is not checkable without R(q)
  // A payload centred at the task point: its gravity load must be −m J_vᵀ g0.
  const VectorXd& q = cfg.q_branch;
  const VectorXd dg = arm.gravity(q, p.pi_true) - arm.gravity(q, p.pi_nominal);
  const VectorXd expected = -pl.mass * (arm.jacobian(q).transpose() * p.task_point.gravity);
  if ((dg - expected).norm() > 1e-6 * (1.0 + expected.norm())) {
    throw std::runtime_error(fmt::format(
        "the payload on the last link of {} is not at the task point: its gravity load differs from -m J^T g0 by "
        "{:.3g} N m",
        arm.name(), (dg - expected).norm()));
  }
  return p;
}

control::SegmentChain make_trajectory(const TrajectoryConfig& t) {
  control::SegmentChain chain(t.start);
  chain.append_from_duration(t.approach_to, t.approach_duration, t.approach_vmax, SegmentStart::AfterPrevious, 0.0);
  chain.append_from_duration(t.slide_to, t.slide_duration, t.slide_vmax, t.lapse_from, t.lapse);
  return chain;
}

VectorXd initial_configuration(const Manipulator& arm, const CaseStudyConfig& cfg) {
  return arm.inverse_kinematics(cfg.trajectory.start, cfg.q_branch);
}

control::ControllerSettings controller_settings(const CaseStudyConfig& cfg, char id, const VectorXd& q0) {
  control::ControllerSettings cs;
  cs.gains = cfg.gains;
  cs.gains.adaptation = (id == 'c' || id == 'd' || id == 'e') ? control::Adaptation::On : control::Adaptation::Off;
  if (cs.gains.adapt()) cs.gains.Gamma = cfg.gamma_diagonal.asDiagonal();
  cs.Ts = cfg.Ts;
  cs.f_commanded = cfg.f_commanded;
  cs.contact_threshold = id == 'e' ? cfg.estimate_threshold : cfg.contact_threshold;
  cs.max_condition = cfg.max_condition;
  cs.posture = {cfg.posture.target.value_or(q0), cfg.posture.gain, cfg.posture.damping, VectorXd()};
  return cs;
}

std::string case_description(char id) {
  switch (id) {
    case 'a': return "(a) no adaptation, payload compensated";
    case 'b': return "(b) no adaptation, payload not compensated";
    case 'c': return "(c) payload not compensated, adaptive law (36)";
    case 'd': return "(d) as (c), pi_hat(0) identified without payload";
    case 'e': return "(e) as (c), force from the momentum observer (no force sensor)";
  }
  throw std::invalid_argument(fmt::format("unknown case '{}': expected a, b, c, d or e", id));
}

CaseResult run_case(const Manipulator& arm, const CaseStudyConfig& cfg, char id, const RunOptions& opt) {
  CaseResult out;
  out.id = id;
  out.robot = arm.name();
  out.description = case_description(id);  // rejects an unknown id before any work
  out.task = cfg.task;
  const CaseParameters P = case_parameters(arm, cfg);
  out.pi_true = P.pi_true;

  const VectorXd q0 = initial_configuration(arm, cfg);
  // π̂(0): the truth with payload in (a), the robot file's π in (b) and (c), identified in (d).
  out.pi_hat0 = (id == 'a') ? P.pi_true : (id == 'd') ? identify_unloaded(arm, cfg, q0).pi_hat : P.pi_nominal;
  const VectorXd& pi_hat0 = out.pi_hat0;
  control::ForcePositionController ctrl(control::TaskFrame(arm, cfg.task, q0), make_trajectory(cfg.trajectory),
                                        controller_settings(cfg, id, q0), pi_hat0);

  out.substeps = opt.substeps.value_or(cfg.substeps);
  control::ContactSimulator sim(arm, P.pi_true, cfg.plane, out.substeps);
  if (opt.plane_x0) sim.set_plane_motion(opt.plane_x0);
  sim.reset({q0, VectorXd::Zero(arm.dof())});

  control::ClosedLoopSettings ls;
  ls.t_final = cfg.duration;
  ls.faults = opt.faults;
  ls.monitor = cfg.monitor;
  ls.monitor.normal = cfg.plane.n;  // the orientation of the surface is known (section 6)
  if (id == 'e') {
    // No force sensor to supervise; the observer's model is the arm and payload as identified
    // beforehand (dynreg identify-payload), here the truth: what a good identification gives.
    ls.monitor.enabled = false;
    ls.observed_force = {true, cfg.monitor.observer_gain, P.pi_true};
  }
  ls.progress = opt.progress;
  out.run = control::run_closed_loop(ctrl, sim, ls);
  out.summary = summarize(out.run, cfg);
  return out;
}

Summary summarize(const control::RunResult& run, const CaseStudyConfig& cfg) {
  Summary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.wall_time_s = run.wall_time_s;
  const Vector3d& n = cfg.plane.n;
  s.force_desired_N = n.dot(cfg.f_commanded);
  const bool oriented = cfg.task == control::TaskKind::PositionOrientation;
  if (run.samples.empty()) {
    s.contact_time_s = s.force_peak_N = s.force_final_N = s.force_rms_error_sliding_N = s.force_estimate_error_rms_N = nan;
    s.z_error_max_sliding_m = s.z_error_final_m = s.param_error_norm_initial = nan;
    s.param_error_norm_max = s.param_error_norm_final = s.slide_start_s = s.slide_end_s = nan;
    s.orientation_error_max_sliding_rad = nan;
    return s;
  }
  std::optional<double> t_contact;
  for (const auto& smp : run.samples) {
    if (smp.f_true.norm() > cfg.contact_threshold) {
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
  double sq = 0, sq_estimate = 0;
  int count = 0, in_contact = 0;
  s.z_error_max_sliding_m = 0;
  s.orientation_error_max_sliding_rad = oriented ? 0.0 : nan;
  for (const auto& smp : run.samples) {
    const auto& st = smp.step;
    const double fn = n.dot(smp.f_true);  // the plane's force: in case (e) st.f is an estimate
    if (smp.f_true.norm() > cfg.contact_threshold) {
      sq_estimate += (smp.f_observer - smp.f_true).squaredNorm();
      ++in_contact;
    }
    s.force_peak_N = std::max(s.force_peak_N, fn);
    s.param_error_norm_max = std::max(s.param_error_norm_max, smp.param_error_norm);
    if (t0 && t1 && st.t >= *t0 - 1e-9 && st.t <= *t1 + 1e-9) {
      const double ef = fn - n.dot(st.fd);
      sq += ef * ef;
      ++count;
      s.z_error_max_sliding_m = std::max(s.z_error_max_sliding_m, std::abs(st.x.z() - st.desired.x.z()));
      if (oriented) s.orientation_error_max_sliding_rad = std::max(s.orientation_error_max_sliding_rad, st.orientation.angle());
    }
  }
  s.force_rms_error_sliding_N = count ? std::sqrt(sq / count) : nan;
  s.force_estimate_error_rms_N = in_contact ? std::sqrt(sq_estimate / in_contact) : nan;
  if (!count) s.z_error_max_sliding_m = s.orientation_error_max_sliding_rad = nan;
  const auto& last = run.samples.back();
  s.force_final_N = n.dot(last.f_true);
  s.z_error_final_m = last.step.x.z() - last.step.desired.x.z();
  s.param_error_norm_initial = run.samples.front().param_error_norm;
  s.param_error_norm_final = last.param_error_norm;
  return s;
}

}  // namespace dynreg::casestudy
