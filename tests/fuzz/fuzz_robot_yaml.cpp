// libFuzzer target for the robot-file loader: parse_robot_text + build_model, and for tiny robots
// (at most 2 joints, small inputs) also derive + reduce, which check declared base parameters.
//
// A robot file may be rejected only with an InputError whose message starts with the file label
// and a position ("fuzz.yaml:" ...). Any other exception, crash, sanitizer report or timeout is a
// bug. Build and run with scripts/fuzz.sh; GiNaC, CLN and yaml-cpp are not instrumented.
#include "derive.hpp"
#include "model.hpp"
#include "parse.hpp"
#include "reduce.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

using namespace dynreg::gen;

namespace {
const char* const label = "fuzz.yaml";
constexpr size_t max_derive_input = 4096;  // time guard: derive only small files
constexpr size_t max_derive_joints = 2;

[[noreturn]] void bug(const char* kind, const char* what) {
  std::fprintf(stderr, "fuzz_robot_loader: %s: %s\n", kind, what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    RobotDescription rd = parse_robot_text(text, label);
    Model m = build_model(rd);
    if (size <= max_derive_input && rd.joints.size() <= max_derive_joints) {
      DerivedPrograms d = derive_programs(m, extra_inputs(m));
      (void)reduce_base_parameters(m, d.regressor_std_id);
    }
  } catch (const InputError& e) {
    // Every rejection names the file; a message without it would not tell the user where.
    if (std::strncmp(e.what(), label, std::strlen(label)) != 0) bug("InputError without the file name", e.what());
  } catch (const std::exception& e) {
    bug("unexpected exception (not an InputError)", e.what());
  } catch (...) {
    bug("unexpected exception", "non-standard exception");
  }
  return 0;
}
