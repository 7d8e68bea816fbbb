#pragma once
// Stage 4 of the generator pipeline: reduce (base parameters).
// Finds a minimal set of base parameters pi = P theta with Y_std = Y P, exactly and without
// expanding the regressor: the standard-parameter regressor program is evaluated exactly (in
// rational arithmetic) at random rational states -- sines and cosines as rational points of the
// unit circle -- and exact Gaussian elimination over the stacked values decides which columns
// are independent and gives every dependent column as an exact combination of earlier ones. No
// floating-point threshold decides anything; a dependency is accepted only when more samples
// leave the rank unchanged. A declared set (robot file `base_parameters`) is verified against
// it: same span, minimal, and then Y = Y_a M^-1.
//
// Then every program of the derivation is expressed in the base parameters: regressor columns
// are recombined, and programs with the parameters as symbols get theta = theta*(pi), a
// standard-parameter vector with P theta* = pi (the lead parameters of the groups).
#include "derive.hpp"

#include <map>
#include <string>
#include <vector>

namespace dynreg::gen {

struct BaseParameters {
  bool declared = false;
  std::vector<std::string> names;   // pi_1..pi_p
  std::vector<GiNaC::ex> values;    // pi_k as an expression of the standard-parameter symbols
  GiNaC::matrix P;                  // p x N, exact: pi = P theta
  std::vector<int> unidentifiable;  // standard parameters with a zero column (drop out entirely)
  // Y = Y_std[:, lead] * Minv: the independent standard columns and the change of basis to the
  // declared set (identity for the automatic set).
  std::vector<int> lead;
  GiNaC::matrix Minv;
  int samples = 0;                  // states the decision was taken on
  // modular: over F_p for two primes, verified on a third (every rational robot); rational:
  // exact arithmetic with the robot's algebraic constants (sqrt(3) from alpha = pi/3).
  enum class Decision { modular, rational } decision = Decision::modular;
  int p() const { return static_cast<int>(names.size()); }
};

BaseParameters reduce_base_parameters(const Model& m, const Program& regressor_std_id);

// The programs of the C ABI over the base parameters pi (symbols `pi`), keyed by the ABI
// table's function names, with every argument's symbols.
struct BasePrograms {
  std::vector<SharedPart> parts;  // as derived: they do not depend on theta
  // task_regressor holds Y_x over pi here, "Yx[i*p + d]"; a function the robot does not have
  // (task.m = 0, task.absent says why) has no program.
  std::map<std::string, Program> programs;
  std::map<std::string, std::vector<GiNaC::realsymbol>> arguments;  // the derivation's, "pi" and "theta"
  TaskShape task;
  bool nominal_complete = false;  // the robot file gave every inertial value
  const Program& program(const std::string& name) const;  // std::logic_error if there is none
};

BasePrograms express_in_base_parameters(const Model& m, const DerivedPrograms& d, const BaseParameters& bp);

}  // namespace dynreg::gen
