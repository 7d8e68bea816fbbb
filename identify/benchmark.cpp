#include "benchmark.hpp"

namespace dynreg::ident {

BenchmarkRun run_benchmark(const RobotModel& r, const std::vector<std::string>& base_names, const std::vector<JointLimits>& limits,
                           const BenchmarkSettings& st) {
  Eigen::VectorXd theta(r.num_std), pi(r.num_base);
  r.nominal_standard_parameters(theta.data());
  r.base_parameters(theta.data(), pi.data());
  const ParameterRoles roles = parameter_roles(r);
  BenchmarkRun run{design_excitation(r, limits, pi, st.excitation), {}, {}, {}, {}, {}};
  // Validation: another excitation, optimized from the random start of another seed.
  ExcitationSettings vs = st.excitation;
  vs.seed = st.validation_seed;
  const FourierTrajectory validation = design_excitation(r, limits, pi, vs).trajectory;
  const double dt = 1 / st.excitation.sample_rate, duration = st.periods * run.excitation.trajectory.period();
  SimulationSettings sim = st.simulation;
  run.identification_log = simulate_tracking(r, roles, pi, sample_trajectory(run.excitation.trajectory, duration, dt), dt, sim);
  sim.seed += 1;  // independent noise
  run.validation_log = simulate_tracking(r, roles, pi, sample_trajectory(validation, duration, dt), dt, sim);
  run.data = build_regression(r, roles, run.identification_log, st.processing);
  run.validation = build_regression(r, roles, run.validation_log, st.processing);
  run.result = identify(r, roles, base_names, run.data, &run.validation, theta, st.processing, st.consistency);
  return run;
}

}  // namespace dynreg::ident
