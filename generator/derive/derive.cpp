// Stage 3: derive. Runs every derivation of derive.hpp.
#include "derive.hpp"
#include "derive_motion.hpp"

#include <stdexcept>

namespace dynreg::gen {

ExtraInputs extra_inputs(const Model& m) {
  ExtraInputs in;
  for (int j = 0; j < m.n; ++j) {
    const std::string i = std::to_string(j + 1);
    in.v.emplace_back("v" + i);
    in.dq.emplace_back("dq" + i);
    in.dqd.emplace_back("dqd" + i);
    in.dqdd.emplace_back("dqdd" + i);
  }
  for (int i = 0; i < 6; ++i) {
    in.r.emplace_back("r" + std::to_string(i + 1));
    in.rd.emplace_back("rd" + std::to_string(i + 1));
  }
  return in;
}

DerivedPrograms derive_programs(const Model& m, const ExtraInputs& in) {
  DerivedPrograms out;
  const SharedPass sl = shared_forward_pass(m, slotine_li_rates(m), "slotine_li_pass", "sl",
                                            "the Slotine-Li forward pass (qd, sigma, sigmad): angular velocities and accelerations");
  const SharedPass id = shared_forward_pass(m, inverse_dynamics_rates(m), "inverse_dynamics_pass", "id",
                                            "the inverse-dynamics forward pass (qd, qdd): angular velocities and accelerations");
  out.parts = {sl.part, id.part};
  derive_kinematics(m, in, out);
  derive_regressors(m, in, sl, id, out);
  derive_rnea(m, in, sl, id, out);
  derive_crba(m, out);
  derive_task(m, in, out);
  out.arguments = {{"q", m.q},         {"qd", m.qd}, {"qdd", m.qdd}, {"sigma", m.sigma}, {"sigmad", m.sigmad},
                   {"v", in.v},        {"r", in.r},  {"rd", in.rd},  {"inv_det", {in.inv_det}},
                   {"dq", in.dq},      {"dqd", in.dqd}, {"dqdd", in.dqdd}};
  return out;
}

const Program& DerivedPrograms::program(const std::string& name) const {
  const auto it = programs.find(name);
  if (it == programs.end()) throw std::logic_error("the derivation has no program for the ABI function '" + name + "'");
  return it->second;
}

}  // namespace dynreg::gen
