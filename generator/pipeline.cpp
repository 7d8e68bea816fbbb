#include "pipeline.hpp"

#include <chrono>

namespace dynreg::gen {

std::vector<OptimizedProgram> optimize_functions(const Model& m, const std::vector<AbiFunction>& fns, Print print) {
  std::vector<OptimizedProgram> out;
  for (const auto& f : fns) {
    // --naive is a baseline for the regressors (what the optimizer gains over printing the
    // expanded expressions); the expanded form of the other functions only grows the file.
    const bool baseline = f.name == "regressor" || f.name == "regressor_id";
    if (print == Print::optimized || !baseline) {
      out.push_back(optimize_program(f.program, f.inputs, Factoring::horner));
      continue;
    }
    Program flat;
    std::vector<GiNaC::ex> e = flatten(f.program, [&](const GiNaC::ex& x) { return m.canon(x); });
    for (size_t k = 0; k < e.size(); ++k) flat.outputs.push_back(Output{f.program.outputs[k].lhs, e[k], f.program.outputs[k].comment});
    out.push_back(optimize_program(flat, f.inputs, Factoring::none));
  }
  return out;
}

PipelineResult run_pipeline(const std::string& file, const EmitOptions& opt, const std::function<void(const char*)>& stage) {
  PipelineResult p;
  auto step = [&](const char* what, double& seconds, auto&& fn) {
    if (stage) stage(what);
    auto t0 = std::chrono::steady_clock::now();
    fn();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stage) stage(nullptr);
  };
  DerivedPrograms derived;
  std::vector<OptimizedProgram> optimized;
  step("reading the robot file", p.seconds_parse, [&] {
    p.desc = parse_robot_file(file);
    p.model = build_model(p.desc);
    p.extra = extra_inputs(p.model);
  });
  step("deriving the recursive programs", p.seconds_derive, [&] { derived = derive_programs(p.model, p.extra); });
  step("finding base parameters", p.seconds_reduce, [&] {
    p.base = reduce_base_parameters(p.model, derived.regressor_std_id);
    p.functions = abi_functions(p.model, express_in_base_parameters(p.model, derived, p.base), p.extra);
  });
  step("optimizing", p.seconds_optimize, [&] { optimized = optimize_functions(p.model, p.functions, opt.print); });
  step("emitting code", p.seconds_emit, [&] { p.code = emit_code(p.model, p.base, p.functions, optimized, opt); });
  return p;
}

}  // namespace dynreg::gen
