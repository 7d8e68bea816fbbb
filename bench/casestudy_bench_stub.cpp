// Built when the runtime (dynreg_casestudy) is not part of the tree: no case-study benchmarks.
#include <cstdio>

#include "casestudy_bench.hpp"

namespace dynreg::bench {
void register_casestudy_benchmarks() {
  std::printf("note: dynreg_casestudy is not built: no control-step or case-study benchmarks\n");
}
}  // namespace dynreg::bench
