// Physical consistency against closed forms: the pseudo-inertia of a solid box, the
// inverse map, a body that cannot exist, and the consistent estimate (its result checked with the
// classical criteria: m >= 0, inertia about the centre of mass positive semidefinite, triangle
// inequalities — not with the pseudo-inertia the code under test uses).
#include "physical_consistency.hpp"
#include "report.hpp"

#include <catch2/catch.hpp>

using namespace dynreg::ident;

namespace {
// Ten standard parameters of a uniform box (sides a, b, c along x, y, z) of mass m whose centre
// is at p (frame coordinates), about the frame origin: parallel-axis theorem by hand.
Eigen::VectorXd box(double m, double a, double b, double c, const Eigen::Vector3d& p) {
  const double Ixx = m * (b * b + c * c) / 12 + m * (p[1] * p[1] + p[2] * p[2]);
  const double Iyy = m * (a * a + c * c) / 12 + m * (p[0] * p[0] + p[2] * p[2]);
  const double Izz = m * (a * a + b * b) / 12 + m * (p[0] * p[0] + p[1] * p[1]);
  Eigen::VectorXd t(10);
  t << m, m * p[0], m * p[1], m * p[2], Ixx, -m * p[0] * p[1], -m * p[0] * p[2], Iyy, -m * p[1] * p[2], Izz;
  return t;
}
bool valid_body(const double* t, double tol) {
  if (t[0] < -tol) return false;
  Eigen::Matrix3d I;
  I << t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9];
  const Eigen::Vector3d c = Eigen::Vector3d(t[1], t[2], t[3]) / t[0];
  I -= t[0] * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  return e.minCoeff() >= -tol && e[0] + e[1] >= e[2] - tol && e[0] + e[2] >= e[1] - tol && e[1] + e[2] >= e[0] - tol;
}
ParameterRoles one_link() {
  ParameterRoles r;
  r.links = 1;
  r.rotor_joint.assign(10, -1), r.viscous_joint.assign(10, -1), r.coulomb_joint.assign(10, -1);
  return r;
}
}  // namespace

TEST_CASE("consistency: the pseudo-inertia of a box is its second-moment matrix", "[identify]") {
  const double m = 3, a = 0.4, b = 0.2, c = 0.1;
  const Eigen::Vector3d p(0.1, -0.2, 0.3);
  const Eigen::VectorXd t = box(m, a, b, c, p);
  // int r r^T dm of the box about the origin: m (diag(a^2, b^2, c^2)/12 + p p^T).
  Eigen::Matrix3d S = m * (Eigen::Vector3d(a * a, b * b, c * c).asDiagonal().toDenseMatrix() / 12 + p * p.transpose());
  const Eigen::Matrix4d J = pseudo_inertia(t.data());
  CHECK((J.topLeftCorner<3, 3>() - S).cwiseAbs().maxCoeff() < 1e-14);
  CHECK((J.topRightCorner<3, 1>() - m * p).cwiseAbs().maxCoeff() < 1e-14);
  CHECK(J(3, 3) == m);
  double back[10];
  link_from_pseudo_inertia(J, back);
  for (int k = 0; k < 10; ++k) CHECK(back[k] == Approx(t[k]).margin(1e-14));
  CHECK(pseudo_inertia_min_eigenvalues(t, 1)[0] > 0);
}

TEST_CASE("consistency: a body violating the triangle inequality has an indefinite pseudo-inertia", "[identify]") {
  Eigen::VectorXd t = box(2, 0.3, 0.3, 0.3, Eigen::Vector3d::Zero());
  t[4] = t[7] + t[9] + 0.01;  // Ixx > Iyy + Izz: no body has this
  CHECK(pseudo_inertia_min_eigenvalues(t, 1)[0] < 0);
}

TEST_CASE("consistency: the consistent estimate reproduces a physical pi^ and repairs an unphysical one", "[identify]") {
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(10, 10);  // every parameter identifiable
  const Eigen::MatrixXd F = Eigen::MatrixXd::Identity(10, 10) * 1e4;
  const Eigen::VectorXd prior = box(1, 0.2, 0.2, 0.2, Eigen::Vector3d(0.05, 0, 0));
  const Eigen::VectorXd physical = box(3, 0.4, 0.2, 0.1, Eigen::Vector3d(0.1, -0.2, 0.3));
  const ConsistentEstimate good = consistent_estimate(P, physical, F, prior, one_link(), ConsistencySettings{});
  CHECK(good.pi_hat_consistent);
  CHECK((good.theta - physical).cwiseAbs().maxCoeff() < 1e-3);
  CHECK(valid_body(good.theta.data(), 1e-12));

  Eigen::VectorXd bad = physical;
  bad[4] = bad[7] + bad[9] + 0.05;  // cannot exist
  const ConsistentEstimate fixed = consistent_estimate(P, bad, F, prior, one_link(), ConsistencySettings{});
  CHECK_FALSE(fixed.pi_hat_consistent);
  CHECK(fixed.distance_sigma > 1);
  CHECK(valid_body(fixed.theta.data(), 1e-12));
  // The repair is the nearest body: moving any one entry of it back towards bad must leave the
  // set of bodies or cost more; at least it is closer to bad than the prior is.
  CHECK((fixed.theta - bad).norm() < (prior - bad).norm());
}

TEST_CASE("consistency: an inertia on the PSD boundary is written so that a robot file's reader takes it", "[identify]") {
  // What identify --robot-out met on the real UR10e: link 1 as a rod, with rounding residue.
  const double rod[6] = {7.5040913965500816e-05, 7.5040913965500816e-05, -9.36528447090908e-106, 0, -1.2231001363927046e-68,
                         -6.9250162327664212e-55};
  const std::array<double, 6> I = robot_file_inertia(rod);
  for (double x : I) CHECK((x == 0 || std::abs(x) >= 1e-100));  // the reader's range
  // Every principal minor strictly positive, in long double (the reader checks them exactly).
  const long double xx = I[0], yy = I[1], zz = I[2], xy = I[3], xz = I[4], yz = I[5];
  CHECK(zz > 0);
  CHECK(xx * yy - xy * xy > 0);
  CHECK(xx * zz - xz * xz > 0);
  CHECK(yy * zz - yz * yz > 0);
  CHECK(xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz) > 0);
  CHECK(I[0] == Approx(rod[0]).epsilon(1e-11));  // nothing a torque would see
  // A tensor well inside the cone is left as it is.
  const double box[6] = {0.5, 0.4, 0.3, 0.01, -0.02, 0.03};
  const std::array<double, 6> B = robot_file_inertia(box);
  for (int k = 0; k < 6; ++k) CHECK(B[k] == box[k]);
}
