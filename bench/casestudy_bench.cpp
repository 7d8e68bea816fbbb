// The runtime in the bench: the full adaptive control step of the case study and the whole case
// study. The control step is replayed on the samples (t, q, qd, f) of one closed-loop run of
// case (c), recorded before the timed loop, in order, through a controller set up as the case
// study sets it up (adaptive law on); at the end of the record a fresh controller is made
// outside the timed region.
#include <benchmark/benchmark.h>

#include <memory>

#include "case_study.hpp"
#include "control/momentum_observer.hpp"
#include "casestudy_bench.hpp"
#include "robot_registry.hpp"

namespace dynreg::bench {

namespace {

struct ControlReplay {
  control::Manipulator arm{casestudy::robot_model("smart3")};
  casestudy::CaseStudyConfig cfg;
  casestudy::CaseParameters P;
  control::ControllerSettings cs;
  std::vector<control::Sample> samples;

  ControlReplay() {
    cfg = casestudy::default_config();
    P = casestudy::case_parameters(arm, cfg);
    cs = casestudy::controller_settings(cfg, 'c', casestudy::initial_configuration(arm, cfg));
    samples = casestudy::run_case(arm, cfg, 'c').run.samples;
  }
  std::unique_ptr<control::ForcePositionController> controller() const {
    return std::make_unique<control::ForcePositionController>(arm, casestudy::make_trajectory(cfg.trajectory), cs,
                                                              P.pi_nominal);
  }
};

}  // namespace

void register_casestudy_benchmarks() {
  auto replay = std::make_shared<ControlReplay>();
  benchmark::RegisterBenchmark("casestudy/control_step", [replay](benchmark::State& st) {
    const auto& S = replay->samples;
    if (S.empty()) {
      st.SkipWithError("no samples recorded");
      return;
    }
    auto ctrl = replay->controller();
    size_t i = 0;
    for (auto _ : st) {
      const control::Sample& s = S[i];
      const control::ControlStep& out = ctrl->step(s.step.t, s.step.q, s.step.qd, s.step.f);
      benchmark::DoNotOptimize(out.tau.data());
      benchmark::ClobberMemory();
      if (++i == S.size()) {
        st.PauseTiming();
        ctrl = replay->controller();
        i = 0;
        st.ResumeTiming();
      }
    }
  });
  // The momentum observer's step of case (e) on the same samples (the arm's true π, the command
  // held): to compare with casestudy/control_step (issue: observer step <= 0.2 x a control step).
  benchmark::RegisterBenchmark("casestudy/observer_step", [replay](benchmark::State& st) {
    const auto& S = replay->samples;
    if (S.empty()) {
      st.SkipWithError("no samples recorded");
      return;
    }
    const int n = replay->arm.dof();
    control::MomentumObserver obs(replay->arm.model(), Eigen::VectorXd::Constant(n, replay->cfg.monitor.observer_gain),
                                  control::TorqueSignal::held);
    Eigen::MatrixXd J;
    Eigen::VectorXd F;
    size_t i = 0;
    for (auto _ : st) {
      const control::Sample& s = S[i];
      obs.update(s.step.t, s.step.q, s.step.qd, replay->P.pi_true);
      obs.hold(s.step.tau);
      replay->arm.jacobian(s.step.q, J);
      obs.external_force(J, F);
      benchmark::DoNotOptimize(F.data());
      benchmark::ClobberMemory();
      if (++i == S.size()) {
        i = 0;
        obs.reset();
      }
    }
  });
  for (const char* id : {"a", "b", "c"}) {
    benchmark::RegisterBenchmark((std::string("casestudy/run_case_") + id).c_str(), [replay, id](benchmark::State& st) {
      for (auto _ : st) {
        casestudy::CaseResult r = casestudy::run_case(replay->arm, replay->cfg, id[0]);
        benchmark::DoNotOptimize(r.run.samples.data());
        if (r.run.status != control::RunStatus::Completed) st.SkipWithError(r.run.message.c_str());
      }
    })->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("casestudy/whole_abc", [replay](benchmark::State& st) {
    for (auto _ : st) {
      for (char id : {'a', 'b', 'c'}) {
        casestudy::CaseResult r = casestudy::run_case(replay->arm, replay->cfg, id);
        benchmark::DoNotOptimize(r.run.samples.data());
      }
    }
  })->Unit(benchmark::kMillisecond);
}

}  // namespace dynreg::bench
