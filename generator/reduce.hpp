#pragma once
// Stage 4 of the generator pipeline: reduce (base parameters).
// Finds a minimal set of base parameters pi = P theta with Y_std = Y P, exactly: the columns of
// Y_std are vectors over the rationals in the basis of canonical monomials, and exact Gaussian
// elimination (no floating-point rank threshold) decides which are independent. A declared set
// (robot file `base_parameters`) is verified against it: same span, minimal, and then Y = Y_a M^-1.
#include "derive.hpp"

#include <string>
#include <vector>

namespace dynreg::gen {

struct BaseParameters {
  bool declared = false;
  std::vector<std::string> names;   // pi_1..pi_p
  std::vector<GiNaC::ex> values;    // pi_k as an expression of the standard-parameter symbols
  GiNaC::matrix P;                  // p x N, exact: pi = P theta
  GiNaC::matrix Y, Y_id;            // n x p
  std::vector<GiNaC::matrix> B, C, g;  // per base parameter
  std::vector<int> unidentifiable;  // standard parameters with a zero column (drop out entirely)
  // Y = Y_std[:, lead] * Minv: the independent standard columns and the change of basis to the
  // declared set (identity for the automatic set). Lets other formulations (derive_ne) produce
  // the base regressor from standard-parameter columns.
  std::vector<int> lead;
  GiNaC::matrix Minv;
  int p() const { return static_cast<int>(names.size()); }
};

BaseParameters reduce_base_parameters(const Model& m, const Dynamics& dyn);

}  // namespace dynreg::gen
