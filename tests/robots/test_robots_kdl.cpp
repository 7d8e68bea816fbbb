// Every shipped robot against Orocos KDL (Debian's liborocos-kdl-dev), an external
// implementation of inverse dynamics (ChainIdSolver_RNE) and of the joint-space mass matrix,
// Coriolis and gravity terms (ChainDynParam).
//
// KDL has no rotor or friction model: rotor inertias and friction coefficients are set to 0 (the
// rigid part is compared; tests/robots/test_robots_oracle.cpp covers the rest with the numeric
// oracle). Standard parameters theta (about the reference point, in frame-i axes) are mapped to
// KDL's RigidBodyInertia(m, centre of mass, rotational inertia ABOUT THE CENTRE OF MASS), in the
// axes of the KDL segment's tip frame; the first test case pins these KDL conventions down.
#include <catch2/catch.hpp>

#include "robot_table.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

#include <memory>

using namespace robots_test;

namespace {

KDL::Frame rot_x_trans_x(double alpha, double a) {  // Rx(alpha) Tx(a) = Tx(a) Rx(alpha)
  return KDL::Frame(KDL::Rotation::RotX(alpha), KDL::Vector(a, 0, 0));
}

// One link's inertia for KDL: theta (10 parameters about the reference point, in the axes of the
// link frame F) -> RigidBodyInertia in the tip frame T of the KDL segment, where F_to_T is the pose
// of T in F and ref the reference point in F.
KDL::RigidBodyInertia kdl_inertia(const double* t, const Eigen::Vector3d& ref, const KDL::Frame& F_to_T) {
  const double m = t[0];
  REQUIRE(m > 0.0);
  const Eigen::Vector3d c = Eigen::Vector3d(t[1], t[2], t[3]) / m;  // COM relative to the reference point
  Eigen::Matrix3d Iref;
  Iref << t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9];
  const Eigen::Matrix3d Ic = Iref - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const Eigen::Vector3d com_F = ref + c;
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) R(r, k) = F_to_T.M(r, k);
  const Eigen::Vector3d p(F_to_T.p.x(), F_to_T.p.y(), F_to_T.p.z());
  const Eigen::Vector3d com_T = R.transpose() * (com_F - p);
  const Eigen::Matrix3d Ic_T = R.transpose() * Ic * R;
  return KDL::RigidBodyInertia(m, KDL::Vector(com_T(0), com_T(1), com_T(2)),
                               KDL::RotationalInertia(Ic_T(0, 0), Ic_T(1, 1), Ic_T(2, 2), Ic_T(0, 1), Ic_T(0, 2), Ic_T(1, 2)));
}

// The robot as a KDL chain, with the link inertias of theta.
//  * Standard DH: segment i = joint about/along z_{i-1}, then Frame::DH(a, alpha, d, theta), so its
//    tip frame is DH frame i: the link frame itself.
//  * Modified DH: a fixed first segment Rx(alpha_0) Tx(a_0); then segment i = joint about/along z,
//    then Rz(theta_i) Tz(d_i) Rx(alpha_i) Tx(a_i) (the NEXT entry's a, alpha; nothing after the
//    last), so the tip of segment i is frame i moved by the next Rx Tx: the inertia is moved there.
KDL::Chain kdl_chain(const RobotSpec& r, const Vec& th) {
  KDL::Chain ch;
  const int n = r.n();
  if (r.modified_dh) ch.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), rot_x_trans_x(r.joints[0].alpha, r.joints[0].a)));
  for (int i = 0; i < n; ++i) {
    const JointSpec& j = r.joints[i];
    const KDL::Joint joint(j.prismatic ? KDL::Joint::TransZ : KDL::Joint::RotZ);
    Eigen::Vector3d ref = Eigen::Vector3d::Zero();
    if (r.previous_frame) {  // the origin of frame i-1 in frame i, fixed in link i:
      REQUIRE(!j.prismatic);
      if (!r.modified_dh) {  // o_i = o_{i-1} + d z_{i-1} + a x_i
        ref = Eigen::Vector3d(-j.a, -j.d * std::sin(j.alpha), -j.d * std::cos(j.alpha));
      } else {  // o_i = o_{i-1} + a x_{i-1} + d z_i, fixed in link i only if a = 0
        REQUIRE(j.a == 0.0);
        ref = Eigen::Vector3d(0, 0, -j.d);
      }
    }
    if (!r.modified_dh) {
      const KDL::Frame tip = KDL::Frame::DH(j.a, j.alpha, j.d, j.theta);
      ch.addSegment(KDL::Segment(joint, tip, kdl_inertia(&th[10 * i], ref, KDL::Frame::Identity())));
    } else {
      const KDL::Frame next = i + 1 < n ? rot_x_trans_x(r.joints[i + 1].alpha, r.joints[i + 1].a) : KDL::Frame::Identity();
      const KDL::Frame tip = KDL::Frame(KDL::Rotation::RotZ(j.theta), KDL::Vector(0, 0, j.d)) * next;
      ch.addSegment(KDL::Segment(joint, tip, kdl_inertia(&th[10 * i], ref, next)));
    }
  }
  return ch;
}

// KDL solvers keep a reference to their chain: keep both together.
struct KdlModel {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  KdlModel(const RobotSpec& r, const Vec& th) : chain(kdl_chain(r, th)) {
    const KDL::Vector g(r.gravity[0], r.gravity[1], r.gravity[2]);
    id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, g);
    dyn = std::make_unique<KDL::ChainDynParam>(chain, g);
    fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
  }
};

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

// At 100 random states and random physical parameters (rigid part): x, tau, B, g and C qd.
void check_against_kdl(const RobotSpec& r) {
  INFO(r.name);
  const int n = r.n();
  std::mt19937_64 rng(31337);
  double w_x = 0, w_id = 0, w_fused = 0, w_B = 0, w_g = 0, w_c = 0, w_fd = 0;
  for (int k = 0; k < 100; ++k) {
    // Rigid part only: rotor inertias and friction 0.
    const Vec th = random_theta(r, rng, false, false);
    const Vec pi = base_of(r, th);
    const State s = random_state(r, rng);
    KdlModel kdl(r, th);
    REQUIRE(kdl.chain.getNrOfJoints() == static_cast<unsigned>(n));

    KDL::Frame tip;
    REQUIRE(kdl.fk->JntToCart(jnt(s.q), tip) >= 0);
    Vec x(3);
    r.abi.position(s.q.data(), x.data());
    w_x = std::max(w_x, rel_err(x, Vec{tip.p.x(), tip.p.y(), tip.p.z()}));

    KDL::JntArray tau(n);
    const KDL::Wrenches f_ext(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
    REQUIRE(kdl.id->CartToJnt(jnt(s.q), jnt(s.qd), jnt(s.qdd), f_ext, tau) >= 0);
    w_id = std::max(w_id, rel_err(tau_id(r, s, pi), vec(tau)));
    w_fused = std::max(w_fused, rel_err(fused_inverse_dynamics(r, s, pi), vec(tau)));

    KDL::JntSpaceInertiaMatrix H(n);
    REQUIRE(kdl.dyn->JntToMass(jnt(s.q), H) >= 0);
    Vec Bk(n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Bk[i * n + j] = H(i, j);
    w_B = std::max(w_B, rel_err(mass(r, s.q, pi), Bk));

    KDL::JntArray g(n), cq(n);
    REQUIRE(kdl.dyn->JntToGravity(jnt(s.q), g) >= 0);
    w_g = std::max(w_g, rel_err(grav(r, s.q, pi), vec(g)));
    // KDL's Coriolis vector is C(q, qd) qd (any factorization C gives the same C qd).
    REQUIRE(kdl.dyn->JntToCoriolis(jnt(s.q), jnt(s.qd), cq) >= 0);
    w_c = std::max(w_c, rel_err(matvec(coriolis(r, s.q, s.qd, pi), s.qd, n), vec(cq)));
    // Forward dynamics of a random tau against KDL's H^-1 (tau - C qd - g), solved by Eigen.
    Eigen::VectorXd t = Eigen::VectorXd::Random(n) * 10.0, rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = t[i] - cq(i) - g(i);
    const Eigen::VectorXd qdd_kdl = H.data.ldlt().solve(rhs);
    Vec qdd(n);
    REQUIRE(r.abi.forward_dynamics(s.q.data(), s.qd.data(), t.data(), pi.data(), qdd.data()) == 0);
    w_fd = std::max(w_fd, rel_err(qdd, Vec(qdd_kdl.data(), qdd_kdl.data() + n)));
  }
  UNSCOPED_INFO(r.name << " vs KDL, worst relative errors: x " << w_x  << ", tau " << w_id << ", inverse_dynamics " << w_fused << ", B " << w_B
                       << ", g " << w_g << ", C qd " << w_c << ", forward dynamics " << w_fd);
  CHECK(w_x < 1e-12);
  CHECK(w_id < 1e-10);
  CHECK(w_fused < 1e-10);
  CHECK(w_B < 1e-10);
  CHECK(w_g < 1e-10);
  CHECK(w_c < 1e-10);
  CHECK(w_fd < 1e-9);  // through B^-1: the condition number of B enters
}

}  // namespace

TEST_CASE("KDL conventions used here: inertia about the COG, tensor elements, DH frames", "[robots][kdl]") {
  // RigidBodyInertia(m, c, Ic) takes Ic about the centre of gravity and stores the inertia about
  // the reference point: Ic + m (c.c E - c c^T).
  const double m = 2.0;
  const KDL::Vector c(0.1, -0.2, 0.3);
  const KDL::RotationalInertia Ic(0.5, 0.6, 0.7, 0.01, -0.02, 0.03);
  const KDL::RotationalInertia Iref = KDL::RigidBodyInertia(m, c, Ic).getRotationalInertia();
  const double cc = KDL::dot(c, c);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double expect = Ic.data[3 * a + b] + m * ((a == b ? cc : 0.0) - c(a) * c(b));
      CHECK(Iref.data[3 * a + b] == Approx(expect).margin(1e-15));
    }
  // RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz) takes the tensor ELEMENTS (matrix entries).
  const KDL::Vector Iw = Ic * KDL::Vector(0, 1, 0);
  CHECK(Iw.x() == 0.01);
  CHECK(Iw.y() == 0.6);
  CHECK(Iw.z() == 0.03);
  // Frame::DH = Rz(theta) Tz(d) Tx(a) Rx(alpha); DH_Craig1989 = Rx(alpha) Tx(a) Rz(theta) Tz(d).
  const double a = 0.3, al = 0.7, d = -0.4, th = 1.1;
  const KDL::Frame dh = KDL::Frame(KDL::Rotation::RotZ(th)) * KDL::Frame(KDL::Vector(0, 0, d)) *
                        KDL::Frame(KDL::Vector(a, 0, 0)) * KDL::Frame(KDL::Rotation::RotX(al));
  const KDL::Frame craig = KDL::Frame(KDL::Rotation::RotX(al)) * KDL::Frame(KDL::Vector(a, 0, 0)) *
                           KDL::Frame(KDL::Rotation::RotZ(th)) * KDL::Frame(KDL::Vector(0, 0, d));
  CHECK(KDL::Equal(KDL::Frame::DH(a, al, d, th), dh, 1e-14));
  CHECK(KDL::Equal(KDL::Frame::DH_Craig1989(a, al, d, th), craig, 1e-14));
}

TEST_CASE("every shipped robot: generated dynamics equal KDL's", "[robots][kdl]") {
  for (const auto& r : shipped_robots()) check_against_kdl(r);
}
