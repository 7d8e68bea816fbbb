// The paper's claims (section 6, Figures 1-4), asserted on the simulated case study.
// Each case runs once per binary at the default settings (shared below); the step-halving and
// sampling-time checks run their own variants once.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "case_study.hpp"
#include "identified_start.hpp"
#include "robot_registry.hpp"
#include "outputs.hpp"

using namespace dynreg;
using namespace dynreg::control;
using casestudy::CaseResult;

namespace {
const Manipulator& arm() {
  static const Manipulator a(casestudy::robot_model("smart3"));
  return a;
}
const casestudy::CaseStudyConfig& config() {
  static const casestudy::CaseStudyConfig c = casestudy::default_config();
  return c;
}
const CaseResult& result(char id) {
  static std::map<char, CaseResult> cache;
  auto it = cache.find(id);
  if (it == cache.end()) it = cache.emplace(id, casestudy::run_case(arm(), config(), id)).first;
  return it->second;
}
const CaseResult& halved(char id) {  // same case, RK4 step halved
  static std::map<char, CaseResult> cache;
  auto it = cache.find(id);
  if (it == cache.end()) {
    casestudy::RunOptions o;
    o.substeps = 2 * config().substeps;
    it = cache.emplace(id, casestudy::run_case(arm(), config(), id, o)).first;
  }
  return it->second;
}
// Last time at which |f_n − 30| exceeded `band` (the settling time into that band).
double settling_time(const RunResult& run, double band) {
  double t = 0;
  for (const auto& s : run.samples)
    if (std::abs(s.f_true.x() - 30.0) > band) t = s.step.t;  // the plane's force (case (e) has no sensor)
  return t;
}
double max_V_increase_after(const RunResult& run, double t0, double* V0) {
  double worst = 0;
  bool first = true;
  for (size_t k = 1; k < run.samples.size(); ++k) {
    if (run.samples[k - 1].step.t < t0 - 1e-9) continue;
    if (first) *V0 = run.samples[k - 1].lyapunov.V, first = false;
    worst = std::max(worst, run.samples[k].lyapunov.V - run.samples[k - 1].lyapunov.V);
  }
  return worst;
}
const double kApproachEnd = 1.5;  // s: from here on n'x_d is constant (assumption of eq. (32))
}  // namespace

TEST_CASE("all three cases complete without faults, one contact, no loss", "[runtime][casestudy]") {
  for (char id : {'a', 'b', 'c'}) {
    const auto& r = result(id);
    INFO("case " << id << ": " << r.run.message);
    CHECK(r.run.status == RunStatus::Completed);
    CHECK(r.run.t_end == Approx(3.0));
    REQUIRE(r.run.events.size() == 1);
    CHECK(r.run.events[0].kind == MonitorEventKind::ContactSensed);
    for (const auto& s : r.run.samples) REQUIRE((s.step.tau.allFinite() && s.step.pi_hat.allFinite()));
  }
}

TEST_CASE("contact happens where the desired path crosses the real plane", "[runtime][casestudy]") {
  // Closed form: s(t) of the approach trapezoid reaches 0.07 m (x = 0.97 m) in its deceleration:
  // 0.06 + 0.12 τ − 0.09 τ² = 0.07 with τ = t − 5/6.
  const double tau = (0.12 - std::sqrt(0.12 * 0.12 - 4 * 0.09 * 0.01)) / (2 * 0.09);
  const double t_cross = 5.0 / 6.0 + tau;
  for (char id : {'a', 'b', 'c'}) {
    INFO("case " << id);
    CHECK(result(id).summary.contact_time_s >= t_cross);
    CHECK(result(id).summary.contact_time_s <= t_cross + 0.01);
  }
}

TEST_CASE("the contact force settles at 30 N in all three cases (Fig. 1)", "[runtime][casestudy][claim]") {
  // Tolerance: within ±1.5 N of 30 N from t = 1.6 s on (0.1 s after the end of the approach),
  // sliding included; within ±0.05 N at the end (t = 3 s).
  for (char id : {'a', 'b', 'c'}) {
    const auto& s = result(id).summary;
    INFO("case " << id << ": settling time into ±1.5 N " << settling_time(result(id).run, 1.5) << " s, final "
                 << s.force_final_N << " N, rms in sliding " << s.force_rms_error_sliding_N << " N");
    CHECK(settling_time(result(id).run, 1.5) <= 1.6);
    CHECK(s.force_final_N == Approx(30.0).margin(0.05));
    CHECK(s.force_rms_error_sliding_N < 0.5);
    CHECK(s.force_peak_N > 100.0);  // the approach overshoot of Fig. 1 is there
  }
  // "practically the same in the three cases": the histories differ by little after 1.6 s.
  double worst = 0;
  const auto& A = result('a').run.samples;
  for (char id : {'b', 'c'}) {
    const auto& B = result(id).run.samples;
    for (size_t k = 0; k < A.size(); ++k)
      if (A[k].step.t >= 1.6) worst = std::max(worst, std::abs(A[k].step.f.x() - B[k].step.f.x()));
  }
  CHECK(worst < 2.0);
}

TEST_CASE("the normal position settles where eq. (15) puts it: x0 + f_d/k", "[runtime][casestudy]") {
  for (char id : {'a', 'b', 'c'}) {
    INFO("case " << id);
    CHECK(result(id).run.samples.back().step.x.x() == Approx(0.97 + 30.0 / 1e5).margin(2e-6));
  }
}

TEST_CASE("z error in sliding: (b) clearly larger than (a) and (c); (c) recovers (Fig. 3)", "[runtime][casestudy][claim]") {
  const auto &a = result('a').summary, &b = result('b').summary, &c = result('c').summary;
  INFO("max |z error| in sliding: a " << a.z_error_max_sliding_m << ", b " << b.z_error_max_sliding_m << ", c "
                                      << c.z_error_max_sliding_m << " m; final: a " << a.z_error_final_m << ", b "
                                      << b.z_error_final_m << ", c " << c.z_error_final_m);
  // Margin: at least 10x. (b) sags under the uncompensated 12 kg: about m g / (λ1 k_D) = 1.5 mm.
  CHECK(b.z_error_max_sliding_m > 10.0 * a.z_error_max_sliding_m);
  CHECK(b.z_error_max_sliding_m > 10.0 * c.z_error_max_sliding_m);
  CHECK(b.z_error_max_sliding_m == Approx(12.0 * 9.81 / (200.0 * 400.0)).epsilon(0.1));
  // (c) recovers: its final z error is within 10 µm of (a)'s and below 2 % of (b)'s.
  CHECK(std::abs(c.z_error_final_m - a.z_error_final_m) < 1e-5);
  CHECK(std::abs(c.z_error_final_m) < 0.02 * std::abs(b.z_error_final_m));
  // ... and it did start like (b): early in the approach its error was of (b)'s order.
  double early_c = 0;
  for (const auto& s : result('c').run.samples)
    if (s.step.t < 0.3) early_c = std::max(early_c, std::abs(s.step.x.z() - s.step.desired.x.z()));
  CHECK(early_c > 0.3 * b.z_error_max_sliding_m);
}

TEST_CASE("the parameter-error norm stays bounded in (c) (Fig. 4)", "[runtime][casestudy][claim]") {
  const auto& r = result('c');
  const auto& s = r.summary;
  CHECK(std::isfinite(s.param_error_norm_max));
  CHECK(s.param_error_norm_initial == Approx((result('b').pi_true - casestudy::case_parameters(arm(), config()).pi_nominal).norm()));
  CHECK(s.param_error_norm_max <= 1.5 * s.param_error_norm_initial);
  // The Lyapunov bound: for t ≥ t1, ½π̃ᵀΓ⁻¹π̃ ≤ V(t) ≤ V(t1), so ‖π̃‖ ≤ sqrt(2 V(t1) λmax(Γ)).
  double V1 = 0;
  for (const auto& smp : r.run.samples)
    if (smp.step.t >= kApproachEnd - 1e-9) {
      V1 = smp.lyapunov.V;
      break;
    }
  const double bound = std::sqrt(2.0 * V1 * (1.0 + 1e-6) * config().gamma_diagonal.maxCoeff());
  for (const auto& smp : r.run.samples)
    if (smp.step.t >= kApproachEnd) REQUIRE(smp.param_error_norm <= bound);
  // (a) has no error, (b) a constant one.
  CHECK(result('a').summary.param_error_norm_max == 0.0);
  CHECK(result('b').summary.param_error_norm_final == result('b').summary.param_error_norm_initial);
}

TEST_CASE("case (a): after contact, V of eq. (31) does not increase beyond discretisation tolerance", "[runtime][casestudy][claim]") {
  // From the end of the approach (contact kept, f_d constant, nᵀẋ_d = 0: the assumptions of
  // eq. (32)), V may increase from one sample to the next by at most 1e-3 V(1.5 s); the increase
  // is a sampling effect: it shrinks when T_s is halved.
  double V0 = 0;
  const double inc = max_V_increase_after(result('a').run, kApproachEnd, &V0);
  INFO("V(1.5 s) = " << V0 << ", largest one-step increase " << inc);
  CHECK(V0 > 0.0);
  CHECK(inc <= 1e-3 * V0);
  CHECK(result('a').run.samples.back().lyapunov.V < 1e-3 * V0);  // and it does decrease

  auto cfg = config();
  cfg.Ts = 0.001;
  const auto fine = casestudy::run_case(arm(), cfg, 'a');
  double V0f = 0;
  const double incf = max_V_increase_after(fine.run, kApproachEnd, &V0f);
  INFO("T_s = 1 ms: V(1.5 s) = " << V0f << ", largest one-step increase " << incf);
  CHECK(incf / V0f < 0.5 * inc / V0);
  // Between contact and 1.5 s the set point still moves along n and the impact falls between
  // two samples: V does rise after the f_d switch, but by an amount of order T_s that halves
  // with T_s (2 ms: 0.016, 1 ms: 0.008), i.e. a sampling effect that vanishes as T_s → 0.
  const double tc = result('a').summary.contact_time_s, tcf = fine.summary.contact_time_s;
  double dummy = 0;
  const double inc_c2 = max_V_increase_after(result('a').run, tc + 0.002, &dummy);
  const double inc_c1 = max_V_increase_after(fine.run, tcf + 0.001, &dummy);
  INFO("after contact: largest one-step increase " << inc_c2 << " (2 ms), " << inc_c1 << " (1 ms)");
  CHECK(inc_c1 < 0.6 * inc_c2);
  // Case (c), parameter term included: the same holds.
  double Vc = 0;
  const double inc_c = max_V_increase_after(result('c').run, kApproachEnd, &Vc);
  CHECK(Vc > 1.0);
  CHECK(inc_c <= 1e-5 * Vc);
}

TEST_CASE("halving the integration step changes the results by less than the tolerance", "[runtime][casestudy][claim]") {
  // Tolerance: 0.1 N on the whole force history (issue 4), 1 µm on z, 1e-4 on ‖π̂ − π‖.
  for (char id : {'a', 'b', 'c'}) {
    const auto &r1 = result(id).run, &r2 = halved(id).run;
    REQUIRE(r1.samples.size() == r2.samples.size());
    double df = 0, dz = 0, dp = 0;
    for (size_t k = 0; k < r1.samples.size(); ++k) {
      df = std::max(df, (r1.samples[k].step.f - r2.samples[k].step.f).norm());
      dz = std::max(dz, std::abs(r1.samples[k].step.x.z() - r2.samples[k].step.x.z()));
      dp = std::max(dp, std::abs(r1.samples[k].param_error_norm - r2.samples[k].param_error_norm));
    }
    INFO("case " << id << ": max |Δf| " << df << " N, |Δz| " << dz << " m, |Δ‖π̃‖| " << dp);
    CHECK(df < 0.1);
    CHECK(dz < 1e-6);
    CHECK(dp < 1e-4);
    CHECK(result(id).summary.force_peak_N == Approx(halved(id).summary.force_peak_N).margin(0.1));
    CHECK(result(id).summary.z_error_max_sliding_m == Approx(halved(id).summary.z_error_max_sliding_m).margin(1e-6));
  }
}

TEST_CASE("the other reading of the lapse (from the force switch) keeps the claims", "[runtime][casestudy]") {
  auto cfg = config();
  cfg.trajectory.lapse_from = SegmentStart::AfterForceSwitch;
  const auto b = casestudy::run_case(arm(), cfg, 'b'), c = casestudy::run_case(arm(), cfg, 'c');
  CHECK(b.summary.slide_start_s == Approx(b.summary.contact_time_s + 0.4));
  CHECK(b.run.status == RunStatus::Completed);
  CHECK(c.run.status == RunStatus::Completed);
  CHECK(b.summary.force_final_N == Approx(30.0).margin(0.05));
  CHECK(c.summary.force_final_N == Approx(30.0).margin(0.05));
  CHECK(b.summary.z_error_max_sliding_m > 10.0 * c.summary.z_error_max_sliding_m);
}

// Case (d): (c) started from π̂(0) identified on the arm without payload (identified_start.hpp).
// The truth is the robot file's θ through the generated base_parameters, independent of the
// identification; π_true adds the payload.
namespace {
Eigen::VectorXd pi_unloaded() { return arm().base_parameters(arm().nominal_standard_parameters()); }
const casestudy::IdentifiedStart& identified() {
  static const casestudy::IdentifiedStart s = casestudy::identify_unloaded(
      arm(), config(), casestudy::initial_configuration(arm(), config()));
  return s;
}
}  // namespace

TEST_CASE("case (d): pi^(0) identified without payload is close to the true unloaded pi", "[runtime][casestudy][identified]") {
  const Eigen::VectorXd pi = pi_unloaded();
  const auto& id = identified();
  const Eigen::VectorXd& pi_hat = result('d').pi_hat0;
  REQUIRE(pi_hat.size() == pi.size());
  CHECK(id.excitation_feasible);
  CHECK((pi_hat - id.pi_hat).norm() == 0.0);  // deterministic: the same seeds give the same estimate
  const double err = (pi_hat - pi).norm();
  const double payload = (result('b').pi_true - pi).norm();  // what the payload adds to π
  INFO("|pi^(0) - pi| = " << err << ", |pi| = " << pi.norm() << ", payload's |pi_true - pi| = " << payload);
  // Tolerance: every entry within 4 of its own WLS σ (the identification benchmark's claim), and
  // the whole error below 0.2 % of |π| and below 0.5 % of what the payload adds (measured 0.035 %
  // and 0.056 %).
  for (Eigen::Index i = 0; i < pi.size(); ++i) {
    INFO("pi" << i + 1 << ": " << pi_hat(i) << " vs " << pi(i) << ", sigma " << id.std_dev(i));
    CHECK(std::abs(pi_hat(i) - pi(i)) <= 4.0 * id.std_dev(i));
  }
  CHECK(err < 0.002 * pi.norm());
  CHECK(err < 0.005 * payload);
  CHECK(err > 0.0);  // it was identified from noisy data, not copied from the robot file
}

TEST_CASE("case (d): parameter error starts near (c)'s payload-only error and stays bounded (Fig. 4)",
          "[runtime][casestudy][identified][claim]") {
  const auto &c = result('c').summary, &d = result('d').summary;
  const auto& r = result('d');
  INFO("param error: c " << c.param_error_norm_initial << " -> " << c.param_error_norm_final << ", d "
                         << d.param_error_norm_initial << " -> " << d.param_error_norm_final << " (max " << d.param_error_norm_max << ")");
  CHECK(r.run.status == RunStatus::Completed);
  // Triangle inequality: |‖π̂(0) − π_true‖ − ‖π − π_true‖| ≤ ‖π̂(0) − π‖.
  CHECK(std::abs(d.param_error_norm_initial - c.param_error_norm_initial) <= (r.pi_hat0 - pi_unloaded()).norm() * (1 + 1e-9));
  CHECK(d.param_error_norm_initial == Approx(c.param_error_norm_initial).epsilon(0.005));  // within 0.5 %
  CHECK(d.param_error_norm_max <= 1.5 * d.param_error_norm_initial);
  CHECK(d.param_error_norm_final < d.param_error_norm_initial);
  double V1 = 0;  // the Lyapunov bound of (c) holds for (d) too
  for (const auto& smp : r.run.samples)
    if (smp.step.t >= kApproachEnd - 1e-9) {
      V1 = smp.lyapunov.V;
      break;
    }
  const double bound = std::sqrt(2.0 * V1 * (1.0 + 1e-6) * config().gamma_diagonal.maxCoeff());
  for (const auto& smp : r.run.samples)
    if (smp.step.t >= kApproachEnd) REQUIRE(smp.param_error_norm <= bound);
}

TEST_CASE("case (d): z error in sliding well below (b)'s, and it recovers like (c) (Fig. 3)", "[runtime][casestudy][identified][claim]") {
  const auto &a = result('a').summary, &b = result('b').summary, &c = result('c').summary, &d = result('d').summary;
  INFO("max |z error| in sliding: b " << b.z_error_max_sliding_m << ", c " << c.z_error_max_sliding_m << ", d "
                                      << d.z_error_max_sliding_m << " m; final: a " << a.z_error_final_m << ", c "
                                      << c.z_error_final_m << ", d " << d.z_error_final_m);
  CHECK(b.z_error_max_sliding_m > 10.0 * d.z_error_max_sliding_m);
  CHECK(std::abs(d.z_error_final_m - a.z_error_final_m) < 1e-5);
  CHECK(std::abs(d.z_error_final_m) < 0.02 * std::abs(b.z_error_final_m));
  CHECK(d.force_final_N == Approx(30.0).margin(0.05));
  REQUIRE(result('d').run.events.size() == 1);
  CHECK(result('d').run.events[0].kind == MonitorEventKind::ContactSensed);
}

TEST_CASE("case (d): the identification keys of a configuration are read and checked", "[runtime][casestudy][identified]") {
  using Catch::Matchers::Contains;
  const std::string seed = "initial_branch: [0.0, -1.0, 1.8]\n";
  const auto c = casestudy::load_config_text(seed + "identification: {periods: 3, torque_noise_sigma: 0.1, excitation_seed: 5}\n", "x.yaml");
  CHECK(c.identification.periods == 3);
  CHECK(c.identification.torque_noise_sigma == 0.1);
  CHECK(c.identification.excitation_seed == 5u);
  CHECK(c.identification.harmonics == casestudy::IdentificationConfig().harmonics);  // the rest: defaults
  CHECK_THROWS_WITH(casestudy::load_config_text(seed + "identification: {periods: 0}\n", "x.yaml"),
                    Contains("x.yaml:2:27: identification.periods: expected a positive integer"));
  CHECK_THROWS_WITH(casestudy::load_config_text(seed + "identification: {noise: 1}\n", "x.yaml"),
                    Contains("identification.noise: unknown key"));
  CHECK_THROWS_WITH(casestudy::run_case(arm(), config(), 'f'), Contains("expected a, b, c, d or e"));
}

TEST_CASE("case (e), no force sensor: on the momentum observer's estimate the force settles at 30 N and z stays bounded",
          "[runtime][casestudy][observer][claim]") {
  const auto& e = result('e');
  const auto &se = e.summary, &sb = result('b').summary, &sc = result('c').summary;
  // The estimate against the plane's force once the approach transient is over (t >= 1.6 s).
  double late = 0;
  for (const auto& s : e.run.samples)
    if (s.step.t >= 1.6) late = std::max(late, (s.step.f - s.f_true).norm());
  INFO("(e): settling into ±1.5 N " << settling_time(e.run, 1.5) << " s, final " << se.force_final_N << " N, rms in sliding "
                                    << se.force_rms_error_sliding_N << " N, max |z error| in sliding " << se.z_error_max_sliding_m
                                    << " m (c: " << sc.z_error_max_sliding_m << "), estimate error rms in contact "
                                    << se.force_estimate_error_rms_N << " N, after 1.6 s at most " << late << " N");
  REQUIRE(e.run.status == RunStatus::Completed);
  CHECK(se.contact_time_s == Approx(result('c').summary.contact_time_s).margin(0.003));  // no false contact
  CHECK(settling_time(e.run, 1.5) <= 1.6);
  CHECK(se.force_final_N == Approx(30.0).margin(0.05));
  CHECK(se.force_rms_error_sliding_N < 0.5);
  CHECK(sb.z_error_max_sliding_m > 10.0 * se.z_error_max_sliding_m);
  CHECK(std::isfinite(se.force_estimate_error_rms_N));
  CHECK(late < 0.5);
}

TEST_CASE("outputs: CSV columns, summary.json and figures, and nothing left by a failed write", "[runtime][casestudy][outputs]") {
  namespace fs = std::filesystem;
  const std::vector<CaseResult> all = {result('a'), result('b'), result('c'), result('d'), result('e')};
  std::ostringstream csv;
  casestudy::write_csv(csv, all[0]);
  const std::string text = csv.str();
  const std::string header = text.substr(0, text.find('\n'));
  for (const char* col : {"t,", ",q1,", ",qd3,", ",x,", ",z_d,", ",f_x,", ",f_d_x,", ",tau3,", ",pi_hat16,",
                          ",param_error_norm,", ",V,", ",f_true_x,", ",f_hat_z"})
    CHECK_THAT(header, Catch::Matchers::Contains(col));
  CHECK(std::count(text.begin(), text.end(), '\n') == long(all[0].run.samples.size()) + 1);

  const std::string json = casestudy::summary_json(all, config());
  for (const char* key : {"\"cases\"", "\"a\"", "\"b\"", "\"c\"", "\"d\"", "\"contact_time_s\"", "\"force_peak_N\"", "\"force_final_N\"",
                          "\"force_rms_error_sliding_N\"", "\"z_error_max_sliding_m\"", "\"z_error_final_m\"",
                          "\"param_error_norm_initial\"", "\"param_error_norm_max\"", "\"param_error_norm_final\"",
                          "\"wall_time_s\"", "\"e\"", "\"force_estimate_error_rms_N\""})
    CHECK_THAT(json, Catch::Matchers::Contains(key));

  // Case (d) is drawn in Figs 3 and 4 only: two figures, PNG and SVG each.
  const std::string gp = casestudy::gnuplot_script(all, ".");
  size_t d_curves = 0;
  for (size_t at = gp.find("title 'case (d)'"); at != std::string::npos; at = gp.find("title 'case (d)'", at + 1)) ++d_curves;
  CHECK(d_curves == 4);
  CHECK(gp.find("title 'case (d)'") > gp.find("fig3_z_error"));
  // Case (e) is drawn in all four, next to (c); Fig. 1 plots the plane's force (f_true_x), which
  // in (e) differs from the controller's f.
  size_t e_curves = 0;
  for (size_t at = gp.find("title 'case (e)'"); at != std::string::npos; at = gp.find("title 'case (e)'", at + 1)) ++e_curves;
  CHECK(e_curves == 8);

  const fs::path base = fs::temp_directory_path() / fs::path("dynreg_runtime_outputs_" + std::to_string(::getpid()));
  fs::remove_all(base);
  casestudy::write_outputs(base.string(), all, config());
  for (const auto& f : casestudy::output_files(all)) {
    INFO(f);
    CHECK(fs::file_size(base / f) > 0);
  }
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(base)) entries += (void(e), 1);
  CHECK(entries == casestudy::output_files(all).size());  // no staging left behind
  // PNG signature.
  std::ifstream png(base / "fig1_contact_force.png", std::ios::binary);
  char sig[8] = {};
  png.read(sig, 8);
  CHECK(std::string(sig + 1, 3) == "PNG");

  // A failing figure step (gnuplot missing) writes nothing, and says so.
  const fs::path fresh = base / "fresh";
  CHECK_THROWS_WITH(casestudy::write_outputs(fresh.string(), all, config(), "/nonexistent/gnuplot"),
                    Catch::Matchers::Contains("no output written"));
  CHECK(fs::is_empty(fresh));
  // A path below a regular file cannot be created.
  CHECK_THROWS_WITH(casestudy::write_outputs((base / "summary.json" / "sub").string(), all, config()),
                    Catch::Matchers::Contains("cannot create output directory"));
  fs::remove_all(base);
}
