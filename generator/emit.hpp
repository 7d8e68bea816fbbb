#pragma once
// Stage 6 of the generator pipeline: emit.
// Prints the C ABI header (<robot>.h, standard library only), its source (<robot>.cpp) and a
// thin Eigen layer (<robot>.hpp) as straight-line code, with a header that says where it came
// from: generator version, input file and hash, shapes, orderings, base-parameter definitions
// and operation counts before and after optimization.
#include "optimize.hpp"
#include "reduce.hpp"

#include <string>
#include <vector>

namespace dynreg::gen {

struct FunctionStats {
  std::string name;
  OpCount before, after;
};

struct EmitOptions {
  bool optimize = true;      // false: expanded expressions, sin/cos inline, nothing shared
  std::string name_suffix;   // appended to the robot name in every symbol (e.g. "_naive")
};

struct GeneratedFile {
  std::string name;     // e.g. "smart3.h"
  std::string content;
};

struct GeneratedCode {
  std::vector<GeneratedFile> files;
  std::vector<FunctionStats> stats;
};

GeneratedCode emit_code(const Model& m, const Kinematics& k, const Dynamics& d, const BaseParameters& bp,
                        const EmitOptions& opt);

// Writes all files into dir (created if missing) atomically: each to a temporary file first,
// renamed into place only when every file was written. On failure nothing is changed.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files);

// "Iyy1 + Iyy2 + 49/100*m3": a linear combination of the standard parameters, in theta order.
std::string linear_combination_text(const Model& m, const GiNaC::matrix& P, int row);

}  // namespace dynreg::gen
