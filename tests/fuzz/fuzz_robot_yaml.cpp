// libFuzzer target for the YAML robot-file reader: parse_robot_text, then fuzz_robot.hpp (the
// model; derive + reduce for tiny robots). A refusal must be an InputError naming the file
// ("fuzz.yaml:..."): fuzz_target.hpp. Built by tests/fuzz/CMakeLists.txt (DYNREG_FUZZ, clang),
// run by scripts/fuzz.sh yaml; GiNaC, CLN and yaml-cpp are not instrumented.
#include "fuzz_robot.hpp"
#include "fuzz_target.hpp"
#include "parse.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dynreg::fuzz::expect_only_labelled_refusals<dynreg::InputError>("fuzz_robot_yaml", "fuzz.yaml", [&] {
    dynreg::fuzz::model_and_derive(dynreg::gen::parse_robot_text(text, "fuzz.yaml"), size, 4096);
  });
  return 0;
}
