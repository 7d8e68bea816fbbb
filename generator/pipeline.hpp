#pragma once
// The whole generator pipeline in one call:
//   parse -> model -> derive (programs) -> reduce (base parameters) -> optimize -> emit.
// (write is the caller's: the CLI writes the files, the tests compare them.)
// Used by the CLI, the tests (staleness, determinism) and bench (generation time).
#include "emit.hpp"

#include <functional>
#include <string>

namespace dynreg::gen {

struct PipelineResult {
  RobotDescription desc;
  Model model;
  ExtraInputs extra;
  BaseParameters base;
  std::vector<AbiFunction> functions;
  std::vector<AbiHelper> helpers;
  GeneratedCode code;
  double seconds_parse = 0, seconds_derive = 0, seconds_reduce = 0, seconds_optimize = 0, seconds_emit = 0;
  double seconds_total() const { return seconds_parse + seconds_derive + seconds_reduce + seconds_optimize + seconds_emit; }
};

// `stage` is called with a description before each stage and with nullptr after it, so a caller
// can report progress; it may be empty.
PipelineResult run_pipeline(const std::string& robot_file, const EmitOptions& opt,
                            const std::function<void(const char*)>& stage = {});
// The same for a chain picked out of a URDF tree (--base, --tip).
PipelineResult run_pipeline(const std::string& robot_file, const ChainSelection& chain, const EmitOptions& opt,
                            const std::function<void(const char*)>& stage = {});
// The same from a description already parsed (the file is not read again).
PipelineResult run_pipeline(const RobotDescription& desc, const EmitOptions& opt, const std::function<void(const char*)>& stage = {});

// Stage 5 for every function: the optimized DAG of its program (for Print::naive, the flattened
// program with nothing factored for regressor and regressor_id, the two naive baselines).
// `parts`: the optimized programs of the helpers (optimize_part), which the functions import.
std::vector<OptimizedProgram> optimize_functions(const Model& m, const std::vector<AbiFunction>& fns,
                                                 const std::vector<AbiHelper>& helpers,
                                                 const std::vector<OptimizedProgram>& parts, Print print);

}  // namespace dynreg::gen
