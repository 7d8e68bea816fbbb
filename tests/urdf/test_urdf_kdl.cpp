// The URDF robots against Orocos KDL built from the same URDF file by kdl_parser: an independent
// URDF reader (urdfdom) and independent dynamics (ChainIdSolver_RNE, ChainDynParam), with the
// inertial data of the file. Also: the base-parameter count against the numeric rank of the
// stacked standard regressor, the joint-limit constants of the generated header against
// urdfdom's reading of the file, and the URDF SMART-3 and Puma 560 against their DH robot files.
#include <catch2/catch.hpp>

#include "puma560/puma560.h"
#include "puma560_urdf/puma560_urdf.h"
#include "smart3/smart3.h"
#include "smart3_urdf/smart3_urdf.h"
#include "ur5/ur5.h"
#include "panda/panda.h"
#include "iiwa14/iiwa14.h"

#include "eigen_decompositions.hpp"  // <Eigen/Dense>, the decompositions compiled once
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using Vec = std::vector<double>;
constexpr double kPi = 3.14159265358979323846;

// The generated C ABI of one robot (the functions compared here).
struct Abi {
  int n, p, N;
  void (*base_parameters)(const double*, double*);
  void (*nominal_standard_parameters)(double*);
  void (*inverse_dynamics)(const double*, const double*, const double*, const double*, double*);
  void (*mass_matrix)(const double*, const double*, double*);
  void (*coriolis_matrix)(const double*, const double*, const double*, double*);
  void (*gravity)(const double*, const double*, double*);
  void (*regressor_std)(const double*, const double*, const double*, const double*, double*);
};
#define URDF_TEST_ABI(r)                                                                                    \
  Abi {                                                                                                     \
    r##_DOF, r##_NUM_BASE_PARAMS, r##_NUM_STD_PARAMS, r##_base_parameters, r##_nominal_standard_parameters, \
        r##_inverse_dynamics, r##_mass_matrix, r##_coriolis_matrix, r##_gravity, r##_regressor_std          \
  }

struct UrdfRobot {
  std::string name, file, base, tip;
  Abi abi;
};

std::vector<UrdfRobot> urdf_robots() {
  const std::string dir = std::string(DYNREG_SOURCE_DIR) + "/robots/";
  return {{"smart3_urdf", dir + "smart3.urdf", "base_link", "link3", URDF_TEST_ABI(smart3_urdf)},
          {"puma560_urdf", dir + "puma560.urdf", "base_link", "link6", URDF_TEST_ABI(puma560_urdf)},
          {"ur5", dir + "ur5.urdf", "base_link", "wrist_3_link", URDF_TEST_ABI(ur5)},
          {"panda", dir + "panda.urdf", "panda_link0", "panda_link7", URDF_TEST_ABI(panda)},
          {"iiwa14", dir + "iiwa14.urdf", "iiwa_link_0", "iiwa_link_7", URDF_TEST_ABI(iiwa14)}};
}

double max_abs(const Vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
double rel_err(const Vec& a, const Vec& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  const double s = max_abs(b);
  return s > 0 ? d / s : d;
}
KDL::JntArray jnt(const Vec& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a(static_cast<unsigned>(i)) = v[i];
  return a;
}
Vec vec(const KDL::JntArray& a) {
  Vec v(a.rows());
  for (unsigned i = 0; i < a.rows(); ++i) v[i] = a(i);
  return v;
}
Vec uniform(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Vec v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

Vec nominal_pi(const Abi& a) {
  Vec th(a.N), pi(a.p);
  a.nominal_standard_parameters(th.data());
  a.base_parameters(th.data(), pi.data());
  return pi;
}

// Both solvers keep a reference to their chain.
struct Kdl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  explicit Kdl(const UrdfRobot& r) {
    KDL::Tree tree;
    REQUIRE(kdl_parser::treeFromFile(r.file, tree));
    REQUIRE(tree.getChain(r.base, r.tip, chain));
    const KDL::Vector g(0, 0, -9.81);  // dynreg's default gravity, also the URDF robots'
    id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, g);
    dyn = std::make_unique<KDL::ChainDynParam>(chain, g);
  }
};

}  // namespace

TEST_CASE("URDF robots: tau, B, C qd and g equal KDL's from kdl_parser at 100 random states", "[urdf][kdl]") {
  for (const auto& r : urdf_robots()) {
    INFO(r.name);
    const Abi& a = r.abi;
    const int n = a.n;
    Kdl kdl(r);
    REQUIRE(kdl.chain.getNrOfJoints() == static_cast<unsigned>(n));
    const Vec pi = nominal_pi(a);
    std::mt19937_64 rng(20261217);
    double w_tau = 0, w_B = 0, w_c = 0, w_g = 0;
    for (int k = 0; k < 100; ++k) {
      const Vec q = uniform(rng, n, -kPi, kPi), qd = uniform(rng, n, -2, 2), qdd = uniform(rng, n, -3, 3);
      Vec tau(n), B(n * n), C(n * n), g(n);
      a.inverse_dynamics(q.data(), qd.data(), qdd.data(), pi.data(), tau.data());
      a.mass_matrix(q.data(), pi.data(), B.data());
      a.coriolis_matrix(q.data(), qd.data(), pi.data(), C.data());
      a.gravity(q.data(), pi.data(), g.data());
      KDL::JntArray t(n), gk(n), ck(n);
      const KDL::Wrenches f_ext(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
      REQUIRE(kdl.id->CartToJnt(jnt(q), jnt(qd), jnt(qdd), f_ext, t) >= 0);
      w_tau = std::max(w_tau, rel_err(tau, vec(t)));
      KDL::JntSpaceInertiaMatrix H(n);
      REQUIRE(kdl.dyn->JntToMass(jnt(q), H) >= 0);
      Vec Bk(n * n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Bk[i * n + j] = H(i, j);
      w_B = std::max(w_B, rel_err(B, Bk));
      REQUIRE(kdl.dyn->JntToCoriolis(jnt(q), jnt(qd), ck) >= 0);
      Vec Cqd(n, 0.0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Cqd[i] += C[i * n + j] * qd[j];
      w_c = std::max(w_c, rel_err(Cqd, vec(ck)));
      REQUIRE(kdl.dyn->JntToGravity(jnt(q), gk) >= 0);
      w_g = std::max(w_g, rel_err(g, vec(gk)));
    }
    UNSCOPED_INFO(r.name << " vs KDL (kdl_parser), worst relative errors: tau " << w_tau << ", B " << w_B << ", C qd " << w_c
                         << ", g " << w_g);
    CHECK(w_tau < 1e-10);
    CHECK(w_B < 1e-10);
    CHECK(w_c < 1e-10);
    CHECK(w_g < 1e-10);
  }
}

TEST_CASE("URDF robots: base-parameter count = numeric rank of the stacked standard regressor", "[urdf][rank]") {
  for (const auto& r : urdf_robots()) {
    INFO(r.name);
    const Abi& a = r.abi;
    const int n = a.n, N = a.N, samples = 4 * N / n + 4;
    std::mt19937_64 rng(7);
    Eigen::MatrixXd W(samples * n, N);
    for (int k = 0; k < samples; ++k) {
      const Vec q = uniform(rng, n, -kPi, kPi), qd = uniform(rng, n, -2, 2), s = uniform(rng, n, -2, 2),
                sd = uniform(rng, n, -3, 3);
      Vec Y(n * N);
      a.regressor_std(q.data(), qd.data(), s.data(), sd.data(), Y.data());
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < N; ++j) W(k * n + i, j) = Y[i * N + j];
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
    int rank = 0;
    for (int i = 0; i < sv.size(); ++i) rank += sv(i) > 1e-9 * sv(0) ? 1 : 0;
    UNSCOPED_INFO(r.name << ": " << a.p << " base parameters, numeric rank " << rank << ", sigma_p / sigma_1 "
                         << sv(a.p - 1) / sv(0));
    CHECK(rank == a.p);
  }
}

TEST_CASE("URDF robots: the joint-limit constants of the header are the file's (read by urdfdom)", "[urdf][limits]") {
  const std::string file = std::string(DYNREG_SOURCE_DIR) + "/robots/ur5.urdf";
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
  REQUIRE(model);
  const char* joints[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
  const double lo[] = ur5_POSITION_MIN, hi[] = ur5_POSITION_MAX, vel[] = ur5_VELOCITY_LIMIT, eff[] = ur5_EFFORT_LIMIT;
  for (int j = 0; j < 6; ++j) {
    INFO(joints[j]);
    const auto jt = model->getJoint(joints[j]);
    REQUIRE(jt);
    REQUIRE(jt->limits);
    CHECK(lo[j] == jt->limits->lower);
    CHECK(hi[j] == jt->limits->upper);
    CHECK(vel[j] == jt->limits->velocity);
    CHECK(eff[j] == jt->limits->effort);
  }
}

TEST_CASE("URDF SMART-3 and Puma 560 against their DH robot files: same tau for the same physical parameters", "[urdf][dh]") {
  struct Pair {
    const char* name;
    Abi urdf, dh;
  };
  const Pair pairs[] = {{"smart3", URDF_TEST_ABI(smart3_urdf), URDF_TEST_ABI(smart3)},
                        {"puma560", URDF_TEST_ABI(puma560_urdf), URDF_TEST_ABI(puma560)}};
  for (const auto& pr : pairs) {
    INFO(pr.name);
    REQUIRE(pr.urdf.n == pr.dh.n);
    const int n = pr.urdf.n;
    const Vec pu = nominal_pi(pr.urdf);
    // The DH file's nominal parameters with what URDF cannot say (rotor inertias) set to zero.
    Vec th(pr.dh.N), pd(pr.dh.p);
    pr.dh.nominal_standard_parameters(th.data());
    for (int j = 10 * n; j < pr.dh.N; ++j) th[j] = 0;
    pr.dh.base_parameters(th.data(), pd.data());
    std::mt19937_64 rng(99);
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
      const Vec q = uniform(rng, n, -kPi, kPi), qd = uniform(rng, n, -2, 2), qdd = uniform(rng, n, -3, 3);
      Vec tu(n), td(n);
      pr.urdf.inverse_dynamics(q.data(), qd.data(), qdd.data(), pu.data(), tu.data());
      pr.dh.inverse_dynamics(q.data(), qd.data(), qdd.data(), pd.data(), td.data());
      worst = std::max(worst, rel_err(tu, td));
    }
    UNSCOPED_INFO(pr.name << ": URDF vs DH worst relative tau difference " << worst);
    CHECK(worst < 1e-12);
  }
  // Same base-parameter count: the Puma file has no rotors; the SMART-3 file's rotors add one
  // base parameter of their own (Im3; Im1, Im2 join pi1, pi5), which URDF cannot describe.
  CHECK(puma560_urdf_NUM_BASE_PARAMS == puma560_NUM_BASE_PARAMS);
  CHECK(smart3_urdf_NUM_BASE_PARAMS == smart3_NUM_BASE_PARAMS - 1);
}
