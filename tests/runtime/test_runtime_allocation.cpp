// The control step allocates no memory (force_position_controller.hpp, "Real time"): a
// controller that calls malloc in its loop can miss its period in a real-time thread. This
// executable puts its own malloc/calloc/realloc/aligned allocators in front of glibc's (symbol
// interposition: every allocation in the process, libstdc++'s operator new and Eigen's included,
// comes through them) and counts what happens while the controller steps through a recorded
// closed-loop run of the case study: none, from the first step on, also in another thread than
// the one that built the controller (the real-time pattern).
// Not built with the sanitizers (they interpose the allocator themselves).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <thread>

#include "case_study.hpp"
#include "robot_registry.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void* __libc_valloc(size_t);
void* __libc_pvalloc(size_t);
void __libc_free(void*);
}

namespace {
// Plain globals, so that the allocator needs no thread-local storage of its own; volatile, so
// that no optimization moves the flag's stores across the calls counted. One thread counts at a
// time (the other waits in join).
volatile bool counting = false;
volatile long allocations = 0;
// Not inlined: a debugger can stop on it (`break allocation_while_counting`) to show the caller.
[[gnu::noinline]] void allocation_while_counting() { allocations = allocations + 1; }
void count() {
  if (counting) allocation_while_counting();
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(size_t k, size_t n) {
  count();
  return __libc_calloc(k, n);
}
void* realloc(void* p, size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* aligned_alloc(size_t a, size_t n) {
  count();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, size_t a, size_t n) {
  count();
  if (a < sizeof(void*) || (a & (a - 1)) != 0) return EINVAL;
  void* q = __libc_memalign(a, n);
  if (!q) return ENOMEM;
  *p = q;
  return 0;
}
void* memalign(size_t a, size_t n) {
  count();
  return __libc_memalign(a, n);
}
void* valloc(size_t n) {
  count();
  return __libc_valloc(n);
}
void* pvalloc(size_t n) {
  count();
  return __libc_pvalloc(n);
}
void free(void* p) { __libc_free(p); }
}

namespace dynreg::casestudy {
namespace {

enum class StepThread { builder, another };

// Allocations in all steps of a controller set up as case `id` sets it up, replayed on the
// samples (t, q, q̇, f) of that case's closed-loop run, in the thread that built it or another.
long allocations_in_steps(const CaseStudyConfig& cfg, char id, StepThread where, int* counted) {
  const control::Manipulator arm(robot_model(cfg.robot));
  const CaseResult run = run_case(arm, cfg, id);
  REQUIRE(run.run.samples.size() > 100);
  const VectorXd q0 = initial_configuration(arm, cfg);
  control::ForcePositionController ctrl(control::TaskFrame(arm, cfg.task, q0), make_trajectory(cfg.trajectory),
                                        controller_settings(cfg, id, q0), run.pi_hat0);
  long total = 0;
  double worst = 0;  // |τ − τ of the run|: the replay is the run
  const auto replay = [&] {
    for (const control::Sample& sample : run.run.samples) {
      const control::ControlStep& s = sample.step;
      allocations = 0;
      counting = true;
      const control::ControlStep& out = ctrl.step(s.t, s.q, s.qd, s.f);
      counting = false;
      total += allocations;
      worst = std::max(worst, (out.tau - s.tau).norm() / (1 + s.tau.norm()));
    }
  };
  if (where == StepThread::builder) {
    replay();
  } else {
    std::thread t(replay);
    t.join();
  }
  *counted = static_cast<int>(run.run.samples.size());
  CHECK(worst <= 1e-9);
  return total;
}

TEST_CASE("the control step allocates nothing once sized: SMART-3, the paper's case (c)", "[runtime][realtime]") {
  int counted = 0;
  CHECK(allocations_in_steps(default_config(), 'c', StepThread::builder, &counted) == 0);
  CHECK(counted > 1000);
  CHECK(allocations_in_steps(default_config(), 'c', StepThread::another, &counted) == 0);
}

TEST_CASE("the control step allocates nothing once sized: Puma 560, m = 6", "[runtime][realtime]") {
  int counted = 0;
  const CaseStudyConfig cfg = load_config(DYNREG_SOURCE_DIR "/runtime/casestudy/configs/puma560.yaml");
  CHECK(allocations_in_steps(cfg, 'c', StepThread::builder, &counted) == 0);
  CHECK(counted > 1000);
  CHECK(allocations_in_steps(cfg, 'c', StepThread::another, &counted) == 0);
}

TEST_CASE("the allocation counter counts", "[runtime][realtime]") {
  // The spec above could not fail if the interposition did not take: an Eigen vector and a
  // std::string allocate and must be seen.
  allocations = 0;
  counting = true;
  {
    VectorXd v(1000);
    v.setOnes();
    std::string s(100, 'x');
    CHECK(v.sum() + static_cast<double>(s.size()) > 0);
  }
  counting = false;
  CHECK(allocations >= 2);
}

}  // namespace
}  // namespace dynreg::casestudy
