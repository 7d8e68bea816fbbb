// libFuzzer target for the URDF reader: parse_urdf_text (tinyxml2, the tree, fixed-joint and
// off-chain merging, snapping), then fuzz_robot.hpp (the model; derive + reduce for tiny chains).
// A refusal must be an InputError naming the file ("fuzz.urdf:..."): fuzz_target.hpp. Built by
// tests/fuzz/CMakeLists.txt (DYNREG_FUZZ, clang), run by scripts/fuzz.sh urdf.
#include "fuzz_robot.hpp"
#include "fuzz_target.hpp"
#include "parse.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dynreg::fuzz::expect_only_labelled_refusals<dynreg::InputError>("fuzz_robot_urdf", "fuzz.urdf", [&] {
    dynreg::fuzz::model_and_derive(dynreg::gen::parse_urdf_text(text, "fuzz.urdf"), size, 8192);
  });
  return 0;
}
