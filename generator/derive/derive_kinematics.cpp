// Stage 3: kinematics by forward composition of the joint transforms, in frame 0: the origin x
// of the last frame, the position Jacobian J, the geometric Jacobian, and Jdot(q, qd) v.
#include "derive.hpp"
#include "derive_kinematics.hpp"

#include <fmt/format.h>

namespace dynreg::gen {

using GiNaC::ex;


Chain compose(const Model& m, ProgramBuilder& P) {
  static const char* el[9] = {"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
  Chain ch;
  M3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 o = zero3();
  for (int k = 0; k < m.n; ++k) {
    const JointTransform& J = m.joints[k];
    const std::string id = std::to_string(k + 1);
    P.block(fmt::format("frame {}", k + 1));
    V3 z_prev{R[2], R[5], R[8]};
    V3 o_prev = o;
    o = let3(P, o + mul(R, J.p), "o" + id);
    M3 Rk = mat_mul(R, J.R);
    for (int e = 0; e < 9; ++e) Rk[e] = P.let(Rk[e], "R" + id + "_" + el[e]);
    R = Rk;
    if (J.axis_at == AxisAt::parent_origin) ch.axis.push_back(Axis{z_prev, o_prev, k - 1});
    else ch.axis.push_back(Axis{mul(R, J.axis), o, k - 1});  // z_k with modified DH
    ch.pose.push_back(Pose{R, o});
  }
  ch.x = o;
  return ch;
}

V3 jacobian_linear_column(const Model& m, const Chain& ch, int j, const V3& x) {
  const Axis& a = ch.axis[j];
  return m.revolute(j) ? cross(a.z, x - a.point) : a.z;
}

V3 jacobian_angular_column(const Model& m, const Chain& ch, int j) { return m.revolute(j) ? ch.axis[j].z : zero3(); }

// d/dt of column j: z_j turns with the link that carries it, (w_c x z_j); the axis point moves
// with that link too. Velocities come from one forward pass in frame 0.
JacobianDot jacobian_dot_columns(const Model& m, const Chain& ch, ProgramBuilder& P) {
  const int n = m.n;
  P.block("angular velocities and origin velocities in frame 0");
  std::vector<V3> w(n), od(n);
  V3 w_prev = zero3(), od_prev = zero3(), o_prev = zero3();
  for (int k = 0; k < n; ++k) {
    const Axis& a = ch.axis[k];
    const std::string id = std::to_string(k + 1);
    V3 wk = m.revolute(k) ? w_prev + ex(m.qd[k]) * a.z : w_prev;
    w[k] = let3(P, wk, "w0_" + id);
    // o_k - o_{k-1} is fixed in link k (standard DH) or in link k-1 (modified DH), apart from the
    // sliding of a prismatic joint.
    const V3& turn = m.joints[k].axis_at == AxisAt::parent_origin ? w[k] : w_prev;
    V3 odk = od_prev + cross(turn, ch.pose[k].o - o_prev);
    if (!m.revolute(k)) odk = odk + ex(m.qd[k]) * a.z;
    od[k] = let3(P, odk, "od0_" + id);
    w_prev = w[k], od_prev = od[k], o_prev = ch.pose[k].o;
  }
  const V3& xd = od[n - 1];
  JacobianDot d;
  for (int j = 0; j < n; ++j) {
    const Axis& a = ch.axis[j];
    const V3 wc = a.carrier >= 0 ? w[a.carrier] : zero3();
    const V3 zd = cross(wc, a.z);
    if (m.revolute(j)) {
      // The axis point: o_{j-1} (standard DH) or o_j (modified DH), both fixed in the carrier.
      const V3 pd = m.joints[j].axis_at == AxisAt::parent_origin ? (j > 0 ? od[j - 1] : zero3()) : od[j];
      d.linear.push_back(cross(zd, ch.x - a.point) + cross(a.z, xd - pd));
      d.angular.push_back(zd);
    } else {
      d.linear.push_back(zd);
      d.angular.push_back(zero3());
    }
  }
  return d;
}

namespace {

Program position_program(const Model& m) {
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  Chain ch = compose(m, P);
  for (int r = 0; r < 3; ++r) P.output(fmt::format("x[{}]", r), ch.x[r], "xyz"[r] + std::string(""));
  return P.take();
}

Program jacobian_program(const Model& m, int rows) {
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  Chain ch = compose(m, P);
  const int n = m.n;
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < n; ++j) {
      ex e = r < 3 ? jacobian_linear_column(m, ch, j, ch.x)[r] : jacobian_angular_column(m, ch, j)[r - 3];
      P.output(fmt::format("J[{}]", r * n + j), e, fmt::format("row {}, joint {}", r + 1, j + 1));
    }
  return P.take();
}

Program jacobian_dot_program(const Model& m, const std::vector<GiNaC::realsymbol>& v) {
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  Chain ch = compose(m, P);
  const JacobianDot d = jacobian_dot_columns(m, ch, P);
  P.block("Jdot v");
  V3 r = zero3();
  for (int j = 0; j < m.n; ++j) r = r + ex(v[j]) * d.linear[j];
  for (int k = 0; k < 3; ++k) P.output(fmt::format("Jdv[{}]", k), r[k], "xyz"[k] + std::string(""));
  return P.take();
}

}  // namespace

void derive_kinematics(const Model& m, const ExtraInputs& in, DerivedPrograms& out) {
  out.programs["position"] = position_program(m);
  out.programs["jacobian"] = jacobian_program(m, 3);
  out.programs["geometric_jacobian"] = jacobian_program(m, 6);
  out.programs["jacobian_dot_times"] = jacobian_dot_program(m, in.v);
}

}  // namespace dynreg::gen
