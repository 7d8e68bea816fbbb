#include "pipeline.hpp"

#include <chrono>

namespace dynreg::gen {

namespace {

// Short chains only: the flattened form of a program grows exponentially with the chain.
constexpr int max_joints_flattened = 4;

Program flattened(const Model& m, const Program& p) {
  Program flat;
  std::vector<GiNaC::ex> e = flatten(p, [&](const GiNaC::ex& x) { return m.canon(x); });
  for (size_t k = 0; k < e.size(); ++k) flat.outputs.push_back(Output{p.outputs[k].lhs, e[k], p.outputs[k].comment, p.outputs[k].block});
  return flat;
}

}  // namespace

std::vector<OptimizedProgram> optimize_functions(const Model& m, const std::vector<AbiFunction>& fns,
                                                 const std::vector<AbiHelper>& helpers,
                                                 const std::vector<OptimizedProgram>& parts, Print print) {
  std::vector<std::string> vars;
  for (const AbiHelper& h : helpers) vars.push_back(h.part.var);
  std::vector<OptimizedProgram> out;
  for (const auto& f : fns) {
    if (f.body != abi::Body::program) {  // composed by the emitter: nothing to optimize
      out.push_back(optimize_program(f.program, f.inputs, Factoring::horner));
      continue;
    }
    if (print == Print::naive) {
      // --naive is a baseline for the regressors (what the optimizer gains over printing the
      // expanded expressions); the expanded form of the other functions only grows the file.
      const bool baseline = f.name == "regressor" || f.name == "regressor_id";
      out.push_back(baseline ? optimize_program(flattened(m, f.program), f.inputs, Factoring::none)
                             : optimize_program(f.program, f.inputs, Factoring::horner, parts, vars));
      continue;
    }
    OptimizedProgram best = optimize_program(f.program, f.inputs, Factoring::horner, parts, vars);
    // On a short chain, Horner over the expanded outputs of the program can need fewer
    // operations than the program itself (the recursion's intermediate quantities cost more than
    // they share): keep whichever is cheaper. The "before" count stays the program's.
    // (Not for a function with a status check: its steps must stay in order around the check.)
    if (m.n <= max_joints_flattened && !f.program.steps.empty() && !f.guard) {
      OptimizedProgram flat = optimize_program(flattened(m, f.program), f.inputs, Factoring::horner);
      if (flat.after.total() < best.after.total()) {
        flat.before = best.before;
        best = std::move(flat);
      }
    }
    out.push_back(std::move(best));
  }
  return out;
}

PipelineResult run_pipeline(const std::string& file, const EmitOptions& opt, const std::function<void(const char*)>& stage) {
  return run_pipeline(file, ChainSelection{}, opt, stage);
}

namespace {

// The stages after parse, `parse` giving the description (and timed as the first stage).
PipelineResult run_stages(const std::function<RobotDescription()>& parse, const EmitOptions& opt,
                          const std::function<void(const char*)>& stage) {
  PipelineResult p;
  auto step = [&](const char* what, double& seconds, auto&& fn) {
    if (stage) stage(what);
    auto t0 = std::chrono::steady_clock::now();
    fn();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stage) stage(nullptr);
  };
  DerivedPrograms derived;
  std::vector<OptimizedProgram> optimized, parts;
  step("reading the robot file", p.seconds_parse, [&] {
    p.desc = parse();
    p.model = build_model(p.desc);
    p.extra = extra_inputs(p.model);
  });
  step("deriving the recursive programs", p.seconds_derive, [&] { derived = derive_programs(p.model, p.extra); });
  step("finding base parameters", p.seconds_reduce, [&] {
    p.base = reduce_base_parameters(p.model, derived.program("regressor_id"));
    const BasePrograms b = express_in_base_parameters(p.model, derived, p.base);
    p.functions = abi_functions(p.model, b);
    p.helpers = abi_helpers(p.model, b);
  });
  step("optimizing", p.seconds_optimize, [&] {
    for (const AbiHelper& h : p.helpers) parts.push_back(optimize_part(h.part, h.inputs));
    optimized = optimize_functions(p.model, p.functions, p.helpers, parts, opt.print);
  });
  step("emitting code", p.seconds_emit, [&] { p.code = emit_code(p.model, p.base, p.functions, optimized, p.helpers, parts, opt); });
  return p;
}

}  // namespace

PipelineResult run_pipeline(const std::string& file, const ChainSelection& chain, const EmitOptions& opt,
                            const std::function<void(const char*)>& stage) {
  return run_stages([&] { return parse_robot_file(file, chain); }, opt, stage);
}

PipelineResult run_pipeline(const RobotDescription& desc, const EmitOptions& opt, const std::function<void(const char*)>& stage) {
  return run_stages([&] { return desc; }, opt, stage);
}

}  // namespace dynreg::gen
