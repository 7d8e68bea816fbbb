// Fault handling of the controller (issue 7): a near-singular Jacobian, NaN/Inf in a measured
// signal, a force sensor stuck at zero, contact lost mid-sliding. Each is detected and reported;
// the first three stop the run with a clear status (no NaN reaches the logs), a loss of contact
// is reported and the run continues (the controller regains contact).
#include <catch2/catch.hpp>

#include "case_study.hpp"
#include "robot_registry.hpp"

using namespace dynreg;
using namespace dynreg::control;
using Catch::Matchers::Contains;

namespace {
const Manipulator& arm() {
  static const Manipulator a(casestudy::robot_model("smart3"));
  return a;
}
const casestudy::CaseStudyConfig& config() {
  static const casestudy::CaseStudyConfig c = casestudy::default_config();
  return c;
}
void require_finite_logs(const RunResult& r) {
  for (const auto& s : r.samples) {
    REQUIRE(s.step.q.allFinite());
    REQUIRE(s.step.qd.allFinite());
    REQUIRE(s.step.f.allFinite());
    REQUIRE(s.step.tau.allFinite());
    REQUIRE(s.step.pi_hat.allFinite());
    REQUIRE(std::isfinite(s.lyapunov.V));
  }
}
int count(const RunResult& r, MonitorEventKind k) {
  return int(std::count_if(r.events.begin(), r.events.end(), [k](const MonitorEvent& e) { return e.kind == k; }));
}
const double kSlideMid = 2.1;  // s, in the middle of the slide [1.9, 2.5] s
}  // namespace

TEST_CASE("NaN or Inf in a measured signal stops the run with a clear status", "[runtime][faults]") {
  for (MeasuredSignal sig : {MeasuredSignal::q, MeasuredSignal::qd, MeasuredSignal::f}) {
    casestudy::RunOptions o;
    o.faults.non_finite_from = kSlideMid;
    o.faults.non_finite_signal = sig;
    const auto r = casestudy::run_case(arm(), config(), 'c', o);
    INFO(to_string(sig) << ": " << r.run.message);
    CHECK(r.run.status == RunStatus::Fault);
    REQUIRE(r.run.fault);
    CHECK(*r.run.fault == FaultKind::NonFiniteSignal);
    CHECK_THAT(r.run.message, Contains(std::string("signal ") + to_string(sig)) && Contains("NaN or Inf"));
    CHECK(r.run.t_end == Approx(kSlideMid - 0.002));  // the last good sample
    CHECK(r.run.events.back().kind == MonitorEventKind::Fault);
    require_finite_logs(r.run);
  }
}

TEST_CASE("a force sensor stuck at zero mid-sliding is detected and stops the run", "[runtime][faults]") {
  for (char id : {'a', 'b', 'c'}) {
    casestudy::RunOptions o;
    o.faults.force_stuck_zero_from = kSlideMid;
    const auto r = casestudy::run_case(arm(), config(), id, o);
    INFO("case " << id << ": " << r.run.message);
    CHECK(r.run.status == RunStatus::Fault);
    REQUIRE(r.run.fault);
    CHECK(*r.run.fault == FaultKind::ForceSensorStuck);
    CHECK_THAT(r.run.message, Contains("stuck at zero"));
    // Detected within 0.1 s, before the true force grows beyond a few times the set point.
    CHECK(r.run.t_end > kSlideMid);
    CHECK(r.run.t_end < kSlideMid + 0.1);
    CHECK(r.run.samples.back().f_true.x() < 200.0);
    require_finite_logs(r.run);
  }
}

TEST_CASE("contact lost mid-sliding is reported, the run continues and regains contact", "[runtime][faults][contact]") {
  // The surface recedes by 5 mm at t = 2.1 s (a step in the plane), while sliding.
  for (char id : {'a', 'b', 'c'}) {
    casestudy::RunOptions o;
    o.plane_x0 = [](double t) { return Vector3d(t >= kSlideMid ? 0.975 : 0.97, 0, 0); };
    const auto r = casestudy::run_case(arm(), config(), id, o);
    INFO("case " << id << ": " << r.run.message);
    CHECK(r.run.status == RunStatus::Completed);
    CHECK(count(r.run, MonitorEventKind::ContactLost) == 1);
    CHECK(count(r.run, MonitorEventKind::ContactRegained) == 1);
    CHECK(count(r.run, MonitorEventKind::Fault) == 0);
    double t_lost = 0, t_back = 0, fhat_max = 0;
    for (const auto& e : r.run.events) {
      if (e.kind == MonitorEventKind::ContactLost) t_lost = e.t;
      if (e.kind == MonitorEventKind::ContactRegained) t_back = e.t;
    }
    CHECK(t_lost == Approx(kSlideMid).margin(0.004));
    CHECK(t_back > t_lost);
    for (const auto& s : r.run.samples)
      if (s.step.t >= t_lost && s.step.t < t_back) fhat_max = std::max(fhat_max, s.f_observer.x());
    // The stuck-sensor detector's margin: the observer stays well below its 60 N limit.
    INFO("largest observer force while out of contact: " << fhat_max << " N");
    CHECK(fhat_max < 0.75 * config().monitor.stuck_force);
    // Force back at the set point, the end effector on the displaced plane (eq. (15)).
    CHECK(r.summary.force_final_N == Approx(30.0).margin(0.1));
    CHECK(r.run.samples.back().step.x.x() == Approx(0.975 + 30.0 / 1e5).margin(1e-5));
    require_finite_logs(r.run);
  }
}

TEST_CASE("a trajectory into a kinematic singularity stops before J^-1 produces garbage", "[runtime][faults][singularity]") {
  // Approach a point beyond the reach a2 + a3 = 1.5 m with the plane out of the way: the arm
  // stretches (q3 → 0) and cond(J) grows without bound.
  auto cfg = config();
  cfg.plane.x0 = Vector3d(3.0, 0, 0);
  cfg.trajectory.approach_to = Vector3d(1.7, 0, 0);
  cfg.trajectory.approach_vmax = 0.5;
  cfg.trajectory.approach_duration = 2.5;
  cfg.trajectory.slide_to = Vector3d(1.7, 0, 0.03);
  const auto r = casestudy::run_case(arm(), cfg, 'a');
  INFO(r.run.message);
  CHECK(r.run.status == RunStatus::Fault);
  REQUIRE(r.run.fault);
  CHECK(*r.run.fault == FaultKind::SingularJacobian);
  CHECK_THAT(r.run.message, Contains("near-singular Jacobian") && Contains("cond(J)"));
  require_finite_logs(r.run);
  CHECK(r.run.samples.back().step.joint.condition <= cfg.max_condition);
  CHECK(r.run.samples.back().step.joint.condition > 0.5 * cfg.max_condition);
  CHECK(r.run.samples.back().step.x.norm() > 1.45);  // it did get close to full stretch
}
