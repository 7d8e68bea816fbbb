#pragma once
// The whole generator pipeline in one call: parse -> model -> derive -> reduce -> optimize/emit.
// Used by the CLI, the tests (staleness, determinism) and bench (generation time, GiNaC baseline).
#include "emit.hpp"

#include <functional>
#include <string>

namespace dynreg::gen {

struct PipelineResult {
  RobotDescription desc;
  Model model;
  Kinematics kinematics;
  Dynamics dynamics;
  BaseParameters base;
  GeneratedCode code;
  double seconds_parse = 0, seconds_derive = 0, seconds_reduce = 0, seconds_emit = 0;
  double seconds_total() const { return seconds_parse + seconds_derive + seconds_reduce + seconds_emit; }
};

// `stage` is called with a description before each stage and with nullptr after it, so a caller
// can report progress; it may be empty.
PipelineResult run_pipeline(const std::string& robot_file, const EmitOptions& opt,
                            const std::function<void(const char*)>& stage = {});

}  // namespace dynreg::gen
