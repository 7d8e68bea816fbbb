// Excitation design on the SMART-3 (generated code linked in): the optimizer lowers cond(W)
// from its start, and the result meets the joint limits on a grid 10x finer than the design
// grid and starts at rest. The limits are re-checked here from the trajectory's samples.
#include "excitation.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once
#include "regressor_stack.hpp"
#include "robot_model.hpp"
#include "smart3/smart3.h"

#include <catch2/catch.hpp>

using namespace dynreg;
using namespace dynreg::ident;

TEST_CASE("excitation: COBYLA lowers cond(W) and the trajectory stays within the limits", "[identify]") {
  const RobotModel r = DYNREG_ROBOT_MODEL(smart3);
  const std::vector<JointLimits> L = {{-2.5, 2.5, 1.5, 4, {}}, {-1.2, 1.2, 1.5, 4, {}}, {-1.0, 1.5, 2, 6, 400.0}};
  Eigen::VectorXd th(r.num_std), pi(r.num_base);
  r.nominal_standard_parameters(th.data());
  r.base_parameters(th.data(), pi.data());
  ExcitationSettings st;
  st.harmonics = 3;
  st.base_frequency = 0.25;
  st.samples_per_period = 60;
  st.max_evaluations = 1;
  const ExcitationResult start = design_excitation(r, L, pi, st);
  st.max_evaluations = 400;
  const ExcitationResult best = design_excitation(r, L, pi, st);
  REQUIRE(best.feasible);
  CHECK(best.condition_number < 0.5 * start.condition_number);
  // cond(W) recomputed here on the design grid (one period, 60 samples, endpoint excluded).
  std::vector<JointSample> grid;
  for (int i = 0; i < 60; ++i) grid.push_back(best.trajectory.at(best.trajectory.period() * i / 60));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked_regressor(r, grid));
  CHECK(svd.singularValues()[0] / svd.singularValues()[r.num_base - 1] == Approx(best.condition_number).epsilon(1e-9));
  const auto fine = sample_trajectory(best.trajectory, best.trajectory.period(), best.trajectory.period() / 600);
  for (const auto& s : fine) {
    const Eigen::VectorXd tau = inverse_dynamics(r, s, pi);
    for (int j = 0; j < 3; ++j) {
      const auto& l = L[static_cast<size_t>(j)];
      const double slack = 0.02;  // between design samples a limit may be exceeded a little
      CHECK(s.q[j] <= l.position_max + slack * (l.position_max - l.position_min));
      CHECK(s.q[j] >= l.position_min - slack * (l.position_max - l.position_min));
      CHECK(std::abs(s.qd[j]) <= (1 + slack) * l.velocity);
      CHECK(std::abs(s.qdd[j]) <= (1 + slack) * l.acceleration);
      if (l.effort) CHECK(std::abs(tau[j]) <= (1 + slack) * *l.effort);
    }
  }
  CHECK(fine.front().qd.norm() < 1e-12);
  CHECK(fine.back().qd.norm() < 1e-12);
}
