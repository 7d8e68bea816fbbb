#pragma once
// Shared by the generator tests: a shipped robot as (1) its generated C ABI and (2) the
// independent numeric oracle's model built from the same robot file. Only the parse stage is
// shared with the generator (to read the DH numbers); the dynamics come from separate code.
#include "exact_text.hpp"
#include "numeric_dynamics.hpp"
#include "parse.hpp"
#include "robot_model.hpp"

#include <ginac/ginac.h>

#include <string>

namespace dynreg::test {

using dynreg::exact::to_double;

inline oracle::Robot oracle_robot(const std::string& yaml_path) {
  gen::RobotDescription d = gen::parse_robot_file(yaml_path);
  oracle::Robot r;
  for (int k = 0; k < 3; ++k) r.gravity[k] = to_double(d.gravity[k]);
  r.reference_previous_frame = d.reference == gen::InertialReference::previous_frame;
  for (const auto& j : d.joints) {
    oracle::Joint o;
    o.prismatic = j.type == gen::JointType::prismatic;
    o.a = to_double(j.a);
    o.alpha = to_double(j.alpha);
    o.d = to_double(j.d);
    o.theta_offset = to_double(j.theta);
    o.has_rotor = j.rotor.has_value();
    if (o.has_rotor) o.gear_ratio = to_double(j.rotor->gear_ratio);
    r.joints.push_back(o);
  }
  return r;
}

// Scale of a torque row for relative comparisons: the sum of the magnitudes of its terms
// Y_std_ij theta_j (so cancellation cannot make a tolerance meaninglessly tight).
inline double row_scale(const oracle::Vec& Ystd, const oracle::Vec& theta, int row, int N) {
  double s = 0;
  for (int j = 0; j < N; ++j) s += std::abs(Ystd[row * N + j] * theta[j]);
  return std::max(s, 1e-12);
}

}  // namespace dynreg::test
