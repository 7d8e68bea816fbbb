#pragma once
// The simulated identification benchmark: design an excitation, simulate the arm along it with
// stated sensor noise (simulate.hpp), identify, and predict the torques of a separate validation
// trajectory (an excitation optimized from another random start, with independent noise). The truth is the robot
// file's nominal pi; comparing against it is the caller's business (the tests, the benchmark tool).
#include "excitation.hpp"
#include "identification.hpp"
#include "simulate.hpp"

namespace dynreg::ident {

struct BenchmarkSettings {
  ExcitationSettings excitation;
  int periods = 1;           // the log covers this many periods of the excitation
  SimulationSettings simulation;
  ProcessingSettings processing;
  ConsistencySettings consistency;
  unsigned validation_seed = 1234;
};

struct BenchmarkRun {
  ExcitationResult excitation;
  JointLog identification_log, validation_log;
  RegressionData data, validation;
  IdentificationResult result;
};

BenchmarkRun run_benchmark(const RobotModel& robot, const std::vector<std::string>& base_names, const std::vector<JointLimits>& limits,
                           const BenchmarkSettings& settings);

}  // namespace dynreg::ident
