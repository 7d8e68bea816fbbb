#pragma once
// Stage 4, the fast path of the base-parameter decision: the standard regressor program is
// evaluated in modular arithmetic, exactly, at random states of the prime field F_p (sines and
// cosines as points of the unit circle over F_p), and Gaussian elimination over F_p decides which
// columns are independent and gives every dependent column's coefficients mod p. Two primes give
// the coefficients mod p1 p2 (~2^123), rational reconstruction turns them into exact rationals,
// and a third prime on fresh states verifies every dependency. Nothing is rounded; a wrong
// decision needs a random state to hit a proper algebraic subset of F_p^k (probability about
// degree / 2^62 per state) on every one of the states used.
#include "model.hpp"
#include "program.hpp"

#include <optional>
#include <vector>

namespace dynreg::gen {

struct ColumnDependencies {
  std::vector<int> independent;                // in processing order
  std::vector<std::vector<GiNaC::ex>> beta;    // column j = sum_l beta[j][l] column independent[l]; empty if independent or zero
  std::vector<int> zero_columns;
  int samples = 0;
};

// Empty when the program has a constant that is not rational (sqrt(3) from a DH angle of pi/3):
// the caller then decides in exact algebraic arithmetic.
std::optional<ColumnDependencies> modular_dependencies(const Model& m, const Program& regressor_std_id,
                                                       const std::vector<int>& order);

}  // namespace dynreg::gen
