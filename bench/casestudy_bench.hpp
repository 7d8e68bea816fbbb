#pragma once
// Benchmarks of the runtime: one full adaptive control step of the case study (eq. (33) with
// the adaptive law (36)) and the whole case study (cases a, b, c). Registered only when the
// runtime (dynreg_casestudy) is part of the build; otherwise this is a no-op.
namespace dynreg::bench {
void register_casestudy_benchmarks();
}
