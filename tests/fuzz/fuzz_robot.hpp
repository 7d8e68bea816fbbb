#pragma once
// What the two robot-file fuzz targets do with a description their reader accepted: the model,
// and for tiny robots (at most 2 joints, small inputs: a time guard) the derivation and the
// base-parameter reduction, which check declared base parameters.
#include "derive.hpp"
#include "model.hpp"
#include "reduce.hpp"

#include <cstddef>

namespace dynreg::fuzz {

inline void model_and_derive(const gen::RobotDescription& rd, size_t input_size, size_t max_derive_input) {
  constexpr size_t max_derive_joints = 2;
  const gen::Model m = gen::build_model(rd);
  if (input_size <= max_derive_input && rd.joints.size() <= max_derive_joints) {
    const gen::DerivedPrograms d = gen::derive_programs(m, gen::extra_inputs(m));
    (void)gen::reduce_base_parameters(m, d.program("regressor_id"));
  }
}

}  // namespace dynreg::fuzz
