#pragma once
// Stage 3b of the generator pipeline: derive, Newton-Euler form of the regressors.
// The Lagrangian derivation (derive.hpp) gives canonical, expanded expressions: right for
// deciding base parameters exactly, but large as code (every entry a long sum of trig products).
// For the inverse-dynamics regressor Y(q, qd, qd, qdd), where C qd is unique, the recursive
// Newton-Euler formulation gives the same function as a short straight-line program:
//   forward:  link angular velocity w, acceleration dw, and the acceleration a of the link's
//             inertial reference point, minus gravity, in link-frame axes;
//   per link: the 6 x 10 wrench regressor [f; n] about the reference point, linear in
//             (m, m c, I): f = m a + (dw x + w x w x) h,  n = I dw + w x (I w) + h x a;
//   backward: each link's columns transported frame by frame to the base; joint i takes the
//             component along its axis.
// The Slotine-Li regressor with Christoffel C follows by polarization (derive_ne.cpp).
// Rotor and friction columns come from the Lagrangian derivation (they are short).
// The tests check this program against the numeric oracle like every other generated function.
#include "optimize.hpp"
#include "reduce.hpp"

#include <vector>

namespace dynreg::gen {

struct StraightLineProgram {
  std::vector<std::pair<GiNaC::realsymbol, GiNaC::ex>> steps;  // t_k = f(inputs, t_0..t_{k-1})
  std::vector<CodeVar> trig;  // sin/cos of single joint angles the program needs beyond the model's
  GiNaC::matrix outputs;      // n x p: the base regressor (n x N with `standard`)
};

// Returns false (and leaves `out` empty) when the formulation does not apply (modified DH with
// inertial_reference previous_frame); the caller then emits the Lagrangian expressions.
// slotine_li = false: Y(q, qd, qd, qdd); true: Y(q, qd, sigma, sigmad) with Christoffel C (by
// polarization of the Coriolis vector, see derive_ne.cpp).
// standard = true: all N standard-parameter columns instead of the base regressor.
bool derive_regressor_newton_euler(const Model& m, const Dynamics& dyn, const BaseParameters& bp, bool slotine_li,
                                   bool standard, StraightLineProgram& out);

}  // namespace dynreg::gen
