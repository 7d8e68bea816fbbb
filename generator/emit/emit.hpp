#pragma once
// Stage 6 of the generator pipeline: emit (printing only).
// Prints the C ABI header (<robot>.h, standard library only), its source (<robot>.cpp) and a
// thin Eigen layer (<robot>.hpp) from the ABI table and the optimized programs, with a header
// that says where the code came from: generator version, input file and hash, shapes,
// orderings, base-parameter definitions and operation counts before and after optimization.
// Bodies read like the derivation: one commented block per pass and link, per-link names
// (w3_x: angular velocity of link 3), and every store says which entry it is.
#include "abi.hpp"
#include "write.hpp"

#include <string>
#include <vector>

namespace dynreg::gen {

struct FunctionStats {
  std::string name;
  OpCount before, after;
};

// How the code is printed: optimized, or --naive (expanded expressions, sin/cos inline).
enum class Print { optimized, naive };

struct EmitOptions {
  Print print = Print::optimized;
  std::string name_suffix;   // appended to the robot name in every symbol (e.g. "_naive")
};

struct GeneratedCode {
  std::vector<GeneratedFile> files;
  std::vector<FunctionStats> stats;
};

// `helpers` and `parts`: the shared parts and their optimized programs, printed once each as an
// inline helper before the functions that read them.
GeneratedCode emit_code(const Model& m, const BaseParameters& bp, const std::vector<AbiFunction>& fns,
                        const std::vector<OptimizedProgram>& code, const std::vector<AbiHelper>& helpers,
                        const std::vector<OptimizedProgram>& parts, const EmitOptions& opt);

// "Iyy1 + Iyy2 + 49/100*m3": a linear combination of the standard parameters, in theta order.
std::string linear_combination_text(const Model& m, const GiNaC::matrix& P, int row);

}  // namespace dynreg::gen
