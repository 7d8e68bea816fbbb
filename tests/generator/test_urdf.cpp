// The URDF reader and the general joint frames on small inputs checked by hand: fixed-joint
// merging (exact), bodies off the chain locked at zero, snapping with its report, the chain
// selection, and `dynreg convert`'s robot file reading back to the same model exactly.
#include <catch2/catch.hpp>

#include "derive.hpp"
#include "model.hpp"
#include "reduce.hpp"
#include "robot_file_writer.hpp"

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <sstream>

using namespace dynreg::gen;
using dynreg::InputError;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

// link1 moves with joint j1 and carries link1b (fixed, turned by pi/2 about z and raised 0.5 m);
// on link1b a finger slides (prismatic) and link2 turns (j2): two chains end there.
const char* arm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="link1b">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <link name="finger">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="link2"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <joint name="fix" type="fixed">
    <parent link="link1"/>
    <child link="link1b"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267949"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="link1b"/>
    <child link="finger"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="link1b"/>
    <child link="link2"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 1.0000000000001 0"/>
  </joint>
</robot>
)";

numeric num(const ex& e) { return GiNaC::ex_to<numeric>(e); }

}  // namespace

TEST_CASE("URDF: a fixed joint's link merges into its parent body exactly", "[generator][urdf]") {
  RobotDescription d = parse_urdf_text(arm, "arm.urdf", ChainSelection{"", "link1b"});
  REQUIRE(d.joints.size() == 1);
  Model m = build_model(d);
  bool complete = false;
  const std::vector<ex> th = nominal_standard_parameters(m, &complete);
  // By hand: link1 (2 kg at (0.1, 0, 0), diag(0.01, 0.02, 0.03)) plus link1b (1 kg at
  // Rz(pi/2) (0.2, 0, 0) + (0, 0, 0.5) = (0, 0.2, 0.5), diag(0.005, 0.004, 0.006) in link1's
  // axes), the locked finger (0.5 kg at Rz(pi/2) (0, 0.1, 0) + (0, 0, 0.5) = (-0.1, 0, 0.5)),
  // about link1's origin.
  const numeric expect[10] = {numeric(35, 10),   numeric(15, 100),  numeric(2, 10),   numeric(75, 100),
                              numeric(43, 100) /* 0.01 + 0.295 + 0.125 */, numeric(0),
                              numeric(25, 1000) /* -m x z = 0.5*0.1*0.5 */,   numeric(424, 1000) /* 0.04 + 0.254 + 0.13 */,
                              numeric(-1, 10),   numeric(1010, 10000) /* 0.05 + 0.046 + 0.005 */};
  for (int k = 0; k < 10; ++k) {
    INFO(m.theta_names[k]);
    CHECK(num(th[k]) == expect[k]);
  }
  CHECK(complete);
  REQUIRE(d.warnings.size() == 3);
  CHECK(d.warnings[0] == "arm.urdf:34: warning: joint 'fix': <origin rpy> y = 1.5707963267949 taken as pi/2 exactly");
  CHECK(d.warnings[2] ==
        "arm.urdf: warning: movable joints off the chain from 'base' to 'link1b' are locked at zero and their links merged "
        "into the chain's bodies: 'slide', 'j2'");
}

TEST_CASE("URDF: the default tip, a snapped axis and a joint frame composed through a fixed joint", "[generator][urdf]") {
  // Two chains end at link1b's children: the default tip is ambiguous.
  try {
    parse_urdf_text(arm, "arm.urdf");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "arm.urdf:3: several chains start at link 'base' (their last links: 'finger', 'link2'); pick one with --tip LINK");
  }
  RobotDescription d = parse_urdf_text(arm, "arm.urdf", ChainSelection{"", "link2"});
  REQUIRE(d.joints.size() == 2);
  REQUIRE(d.snaps.size() == 2);
  CHECK(d.snaps[1] == "arm.urdf:47: joint 'j2': <axis xyz> component 2 = 1.0000000000001 taken as 1 exactly");
  const JointDesc& j2 = d.joints[1];
  for (int k = 0; k < 3; ++k) CHECK(j2.axis[k].is_equal(ex(k == 1 ? 1 : 0)));
  // Origin of j2 in link1's frame: Tz(0.5) Rz(pi/2), then Tx(1): p = (0, 1, 0.5), R = Rz(pi/2).
  const ex p[3] = {0, 1, numeric(1, 2)}, R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  for (int k = 0; k < 3; ++k) CHECK(j2.origin.p[k].is_equal(p[k]));
  for (int k = 0; k < 9; ++k) CHECK(j2.origin.R[k].is_equal(R[k]));
  REQUIRE(d.joints[0].limits);
  CHECK(*d.joints[0].limits->position_min == -1.0);
  CHECK(*d.joints[0].limits->effort == 10.0);
  CHECK(!d.joints[1].limits);  // continuous, no <limit>
}

TEST_CASE("dynreg convert: the robot file of a URDF reads back to the same model, exactly", "[generator][urdf]") {
  const std::string file = std::string(DYNREG_SOURCE_DIR) + "/robots/ur5.urdf";
  const RobotDescription u = parse_robot_file(file);
  const RobotDescription y = parse_robot_text(robot_file_text(u, "dynreg convert ur5.urdf"), "ur5.yaml");
  const Model mu = build_model(u), my = build_model(y);
  REQUIRE(mu.n == my.n);
  for (int j = 0; j < mu.n; ++j) {
    INFO("joint " << j + 1);
    for (int e = 0; e < 9; ++e) CHECK((mu.joints[j].R[e].subs(GiNaC::lst{mu.s[j], mu.c[j]}, GiNaC::lst{my.s[j], my.c[j]}) - my.joints[j].R[e]).expand().is_zero());
    for (int e = 0; e < 3; ++e) CHECK((mu.joints[j].p[e] - my.joints[j].p[e]).is_zero());
    for (int e = 0; e < 3; ++e) CHECK((mu.joints[j].axis[e] - my.joints[j].axis[e]).is_zero());
  }
  const std::vector<ex> tu = nominal_standard_parameters(mu, nullptr), ty = nominal_standard_parameters(my, nullptr);
  for (int k = 0; k < mu.N(); ++k) CHECK((tu[k] - ty[k]).is_zero());
  for (int j = 0; j < mu.n; ++j) {
    REQUIRE(y.joints[j].limits);
    CHECK(*y.joints[j].limits->position_max == *u.joints[j].limits->position_max);
    CHECK(*y.joints[j].limits->effort == *u.joints[j].limits->effort);
  }
}

TEST_CASE("URDF SMART-3: as many base parameters as the DH SMART-3 without its rotors", "[generator][urdf]") {
  const std::string dir = std::string(DYNREG_SOURCE_DIR) + "/robots/";
  // The DH file without rotors and without its declared set (which names the rotor inertias).
  YAML::Node y = YAML::LoadFile(dir + "smart3.yaml");
  y.remove("base_parameters");
  for (auto j : y["joints"]) j.remove("rotor");
  std::ostringstream os;
  os << y;
  auto count = [](const RobotDescription& d) {
    const Model m = build_model(d);
    const ExtraInputs in = extra_inputs(m);
    return reduce_base_parameters(m, derive_programs(m, in).program("regressor_id")).p();
  };
  const int dh = count(parse_robot_text(os.str(), "smart3-without-rotors.yaml"));
  const int urdf = count(parse_robot_file(dir + "smart3.urdf"));
  CHECK(dh == 15);
  CHECK(urdf == dh);
}

TEST_CASE("general joint frames: any rpy and a tilted axis give the transform of URDF's definition", "[generator][urdf]") {
  // rpy and axis of no special value: exact rational unit-circle points for the angles, the
  // axis made exactly unit (0.6, 0.8 already is; 1/sqrt(2) in decimals is not).
  const char* tilted = R"(<robot name="tilted">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 1.1"/><axis xyz="0 0.6 0.8"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.5 0 0" rpy="0 0.4 0"/><axis xyz="0.70710678118654752 0 0.70710678118654752"/></joint>
</robot>
)";
  const Model m = build_model(parse_urdf_text(tilted, "tilted.urdf"));
  const double q1 = 0.7, q2 = 0.25;
  auto rpy = [](double r, double p, double y) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()));
  };
  // URDF: child frame = origin * Rot(axis, q) (revolute) or origin * Trans(axis q) (prismatic).
  const Eigen::Matrix3d R1 = rpy(0.3, -0.2, 1.1) * Eigen::AngleAxisd(q1, Eigen::Vector3d(0, 0.6, 0.8)).toRotationMatrix();
  const Eigen::Vector3d p1(0.1, -0.2, 0.3);
  const Eigen::Matrix3d R2 = rpy(0, 0.4, 0);
  const Eigen::Vector3d a2 = Eigen::Vector3d(1, 0, 1).normalized(), p2 = Eigen::Vector3d(0.5, 0, 0) + R2 * a2 * q2;
  GiNaC::exmap at{{m.s[0], std::sin(q1)}, {m.c[0], std::cos(q1)}, {m.q[1], q2}};
  auto val = [&](const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e.subs(at))).to_double(); };
  for (int r = 0; r < 3; ++r) {
    CHECK(val(m.joints[0].p[r]) == Approx(p1(r)).margin(1e-15));
    CHECK(val(m.joints[1].p[r]) == Approx(p2(r)).margin(1e-15));
    for (int c = 0; c < 3; ++c) {
      CHECK(val(m.joints[0].R[3 * r + c]) == Approx(R1(r, c)).margin(1e-15));
      CHECK(val(m.joints[1].R[3 * r + c]) == Approx(R2(r, c)).margin(1e-15));
    }
  }
  // Exact: every entry a rational number, R orthogonal exactly, the axis exactly unit.
  const M3 R0 = m.desc.joints[1].origin.R;
  for (int e = 0; e < 9; ++e) CHECK(GiNaC::is_a<numeric>(R0[e]));
  const M3 RRt = mat_mul(R0, transposed(R0));
  for (int e = 0; e < 9; ++e) CHECK((RRt[e] - (e % 4 == 0 ? 1 : 0)).is_zero());
  const V3& a = m.joints[1].axis;
  CHECK((a[0] * a[0] + a[1] * a[1] + a[2] * a[2] - 1).expand().is_zero());
  CHECK(m.desc.snaps.empty());
}
