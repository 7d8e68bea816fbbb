// The control step allocates no memory (force_position_controller.hpp, "Real time"): a
// controller that calls malloc in its loop can miss its period in a real-time thread. This
// executable puts its own malloc/calloc/realloc/aligned allocators in front of glibc's (symbol
// interposition: every allocation in the process, libstdc++'s operator new and Eigen's included,
// comes through them) and counts what happens while the controller steps through a recorded
// closed-loop run of the case study: after the first steps, which size the work arrays, none.
// Not built with the sanitizers (they interpose the allocator themselves).
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdlib>

#include "case_study.hpp"
#include "robot_registry.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
// One thread (Catch2 runs the test cases one after the other); plain globals, so that the
// allocator needs no thread-local storage of its own.
bool counting = false;
long allocations = 0;
// Not inlined: a debugger can stop on it (`break allocation_while_counting`) to show the caller.
[[gnu::noinline]] void allocation_while_counting() { ++allocations; }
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
  *p = __libc_memalign(a, n);
  return *p ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}

namespace dynreg::casestudy {
namespace {

// Allocations of each step of a controller set up as case `id` sets it up, replayed on the
// samples (t, q, q̇, f) of that case's closed-loop run; the first `warmup` steps are not counted.
long allocations_in_steps(const CaseStudyConfig& cfg, char id, int warmup, int* counted) {
  const control::Manipulator arm(robot_model(cfg.robot));
  const CaseResult run = run_case(arm, cfg, id);
  REQUIRE(run.run.samples.size() > static_cast<size_t>(warmup) + 100);
  const VectorXd q0 = initial_configuration(arm, cfg);
  control::ForcePositionController ctrl(control::TaskFrame(arm, cfg.task, q0), make_trajectory(cfg.trajectory),
                                        controller_settings(cfg, id, q0), run.pi_hat0);
  long total = 0;
  *counted = 0;
  for (size_t k = 0; k < run.run.samples.size(); ++k) {
    const control::ControlStep& s = run.run.samples[k].step;
    allocations = 0;
    counting = static_cast<int>(k) >= warmup;
    const control::ControlStep& out = ctrl.step(s.t, s.q, s.qd, s.f);
    counting = false;
    total += allocations;
    if (static_cast<int>(k) >= warmup) ++*counted;
    // The replay is the run: the controller computes what the run's controller computed.
    REQUIRE((out.tau - s.tau).norm() <= 1e-9 * (1 + s.tau.norm()));
  }
  return total;
}

TEST_CASE("the control step allocates nothing once sized: SMART-3, the paper's case (c)", "[runtime][realtime]") {
  int counted = 0;
  CHECK(allocations_in_steps(default_config(), 'c', 2, &counted) == 0);
  CHECK(counted > 1000);
}

TEST_CASE("the control step allocates nothing once sized: Puma 560, m = 6", "[runtime][realtime]") {
  int counted = 0;
  const CaseStudyConfig cfg = load_config(DYNREG_SOURCE_DIR "/runtime/casestudy/configs/puma560.yaml");
  CHECK(allocations_in_steps(cfg, 'c', 2, &counted) == 0);
  CHECK(counted > 1000);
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
