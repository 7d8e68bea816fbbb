#pragma once
// Finite Fourier series excitation trajectory (Swevers, Ganseman, Tukel, De Schutter & Van Brussel,
// "Optimal robot excitation and identification", IEEE T-RA 13(5), 1997), per joint j:
//
//   q_j(t)   = q0_j + sum_{k=1..K} [ a_jk/(k w) sin(k w t) - b_jk/(k w) cos(k w t) ]
//   qd_j(t)  =        sum_k       [ a_jk cos(k w t) + b_jk sin(k w t) ]
//   qdd_j(t) =        sum_k  k w  [ -a_jk sin(k w t) + b_jk cos(k w t) ]
//
// w = 2 pi f (f: base frequency). The series is periodic with period 1/f. Starting (and so, at
// every whole period, ending) at rest means qd_j(0) = sum_k a_jk = 0 and qdd_j(0) = w sum_k k b_jk
// = 0; the free parameters are therefore x_j = (q0_j, a_j2..a_jK, b_j2..b_jK) with
// a_j1 = -sum_{k>=2} a_jk and b_j1 = -sum_{k>=2} k b_jk (2K - 1 per joint, K >= 2).
#include <Eigen/Dense>

namespace dynreg::ident {

struct JointSample {
  Eigen::VectorXd q, qd, qdd;
};

class FourierTrajectory {
 public:
  FourierTrajectory(int dof, int harmonics, double base_frequency);
  int dof() const { return static_cast<int>(q0_.size()); }
  int harmonics() const { return static_cast<int>(a_.cols()); }
  double base_frequency() const { return f_; }
  double period() const { return 1.0 / f_; }
  static int free_parameters_per_joint(int harmonics) { return 2 * harmonics - 1; }
  int num_free_parameters() const { return dof() * free_parameters_per_joint(harmonics()); }

  // x: joint after joint, (q0, a_2..a_K, b_2..b_K) each.
  void set_free_parameters(const Eigen::VectorXd& x);
  Eigen::VectorXd free_parameters() const;
  // Scales every a_jk, b_jk (the motion about q0) by s; q0 stays.
  void scale_motion(double s);

  JointSample at(double t) const;
  const Eigen::VectorXd& offsets() const { return q0_; }
  const Eigen::MatrixXd& a() const { return a_; }
  const Eigen::MatrixXd& b() const { return b_; }

 private:
  double f_;
  Eigen::VectorXd q0_;
  Eigen::MatrixXd a_, b_;  // dof x K
};

}  // namespace dynreg::ident
