#pragma once
// Case (d)'s starting estimate: the base parameters π of the arm WITHOUT payload, identified by
// the identification library (identify/) from a simulated excitation run, in process:
//   1. a Fourier excitation designed for cond(W) (excitation.hpp) within q0 ± the configured
//      half range and the configured velocity and acceleration bounds;
//   2. the arm (true π of the robot file, no payload) tracks it at 1 kHz; the log has q on an
//      18-bit encoder and τ with N(0, σ²) noise (simulate.hpp, seeded);
//   3. filtering, parallel filtering, decimation (identification.hpp, `dynreg identify`'s
//      defaults) and weighted least squares (least_squares.hpp): π̂(0) is the WLS estimate.
// Deterministic: the same configuration gives the same π̂(0).
#include "case_config.hpp"
#include "control/manipulator.hpp"

namespace dynreg::casestudy {

struct IdentifiedStart {
  VectorXd pi_hat;    // π̂(0) (p)
  VectorXd std_dev;   // WLS standard deviation of each entry (p)
  double excitation_condition = 0;  // cond(W) on the design grid
  bool excitation_feasible = false;
  long equations = 0;               // rows of the regression
};

IdentifiedStart identify_unloaded(const control::Manipulator& arm, const CaseStudyConfig& cfg, const VectorXd& q0);

}  // namespace dynreg::casestudy
