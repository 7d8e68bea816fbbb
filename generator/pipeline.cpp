#include "pipeline.hpp"

#include <chrono>

namespace dynreg::gen {

PipelineResult run_pipeline(const std::string& file, const EmitOptions& opt, const std::function<void(const char*)>& stage) {
  PipelineResult p;
  auto step = [&](const char* what, double& seconds, auto&& fn) {
    if (stage) stage(what);
    auto t0 = std::chrono::steady_clock::now();
    fn();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stage) stage(nullptr);
  };
  step("reading the robot file", p.seconds_parse, [&] {
    p.desc = parse_robot_file(file);
    p.model = build_model(p.desc);
  });
  step("deriving kinematics and dynamics", p.seconds_derive, [&] {
    p.kinematics = derive_kinematics(p.model);
    p.dynamics = derive_dynamics(p.model);
  });
  step("finding base parameters", p.seconds_reduce, [&] { p.base = reduce_base_parameters(p.model, p.dynamics); });
  step("optimizing and emitting code", p.seconds_emit,
       [&] { p.code = emit_code(p.model, p.kinematics, p.dynamics, p.base, opt); });
  return p;
}

}  // namespace dynreg::gen
