// Stage 3: the mass matrix B(q; theta) by composite rigid bodies. Backward: the composite body of
// links k.. (mass M, first moment H and inertia I about o_k, frame-k axes). Then column k: the
// wrench the composite needs for a unit acceleration of joint k, carried to the joints below it.
// Rotors add k_r^2 I_m on their joint's diagonal and k_r I_m (a . z_i) against the joints i
// that turn the link they ride on.
#include "derive.hpp"
#include "derive_motion.hpp"

#include <fmt/format.h>

namespace dynreg::gen {

using GiNaC::ex;

namespace {

Sym3 outer_sym(const V3& a, const V3& b) {  // a b^T + b a^T
  return {2 * a[0] * b[0], a[0] * b[1] + a[1] * b[0], a[0] * b[2] + a[2] * b[0],
          2 * a[1] * b[1], a[1] * b[2] + a[2] * b[1], 2 * a[2] * b[2]};
}

// The same body about the point A + d instead of A (axes unchanged):
//   H' = H - M d,  I' = I - 2 (H . d) 1 + d H^T + H d^T + M (|d|^2 1 - d d^T).
Body shifted(const Body& b, const V3& d) {
  Body r;
  r.M = b.M;
  r.H = b.H - b.M * d;
  const ex hd = dot(b.H, d), dd = dot(d, d);
  const Sym3 dh = outer_sym(d, b.H), ddT = outer_sym(d, d);
  for (int e = 0; e < 6; ++e) {
    const bool diag = e == 0 || e == 3 || e == 5;
    r.I[e] = b.I[e] + dh[e] - b.M * GiNaC::numeric(1, 2) * ddT[e] + (diag ? -2 * hd + b.M * dd : ex(0));
  }
  return r;
}

// The body in the axes R x (R: new axes <- old axes), about the same point.
Body rotated(const M3& R, const Body& b) {
  Body r;
  r.M = b.M;
  r.H = mul(R, b.H);
  // R I R^T, column by column.
  V3 c[3];
  for (int j = 0; j < 3; ++j) c[j] = mul(b.I, V3{R[3 * j], R[3 * j + 1], R[3 * j + 2]});  // I R^T e_j
  auto RI = [&](int i, int j) { return R[3 * i] * c[j][0] + R[3 * i + 1] * c[j][1] + R[3 * i + 2] * c[j][2]; };
  r.I = {RI(0, 0), RI(0, 1), RI(0, 2), RI(1, 1), RI(1, 2), RI(2, 2)};
  return r;
}

Body let_body(ProgramBuilder& P, const Body& b, const std::string& id) {
  static const char* el[6] = {"xx", "xy", "xz", "yy", "yz", "zz"};
  Body r;
  r.M = P.let(b.M, "Mc" + id);
  r.H = let3(P, b.H, "Hc" + id);
  for (int e = 0; e < 6; ++e) r.I[e] = P.let(b.I[e], "Ic" + id + "_" + el[e]);
  return r;
}

Body own_body(const Model& m, int k) {
  const Body body = link_parameters(m, k);
  const JointTransform& J = m.joints[k];
  if (J.ref_is_origin) return body;
  return shifted(body, zero3() - J.ref);  // from the reference point to o_k
}

}  // namespace

void derive_crba(const Model& m, DerivedPrograms& out) {
  const int n = m.n;
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  std::vector<Body> comp(n);
  for (int k = n - 1; k >= 0; --k) {
    P.block(fmt::format("link {}, backward pass: composite body of links {}..{}", k + 1, k + 1, n));
    Body b = own_body(m, k);
    if (k + 1 < n) {
      const JointTransform& Jc = m.joints[k + 1];
      const Body child = shifted(rotated(Jc.R, comp[k + 1]), zero3() - Jc.p);
      b.M += child.M;
      b.H = b.H + child.H;
      for (int e = 0; e < 6; ++e) b.I[e] += child.I[e];
    }
    comp[k] = let_body(P, b, std::to_string(k + 1));
  }
  std::vector<std::vector<ex>> B(n, std::vector<ex>(n, ex(0)));
  for (int k = 0; k < n; ++k) {
    P.block(fmt::format("column {}: unit acceleration of joint {}", k + 1, k + 1));
    const JointTransform& J = m.joints[k];
    const Body& c = comp[k];
    V3 f, nn;
    if (m.revolute(k)) {
      // Angular acceleration z about the axis; o_k accelerates as z x (o_k - point of the axis).
      V3 a = J.axis_at == AxisAt::parent_origin ? cross(J.axis, tmul(J.R, J.p)) : zero3();
      f = c.M * a + cross(J.axis, c.H);
      nn = mul(c.I, J.axis) + cross(c.H, a);
    } else {
      f = c.M * J.axis;
      nn = cross(c.H, J.axis);
    }
    std::vector<ex> t = transport_to_joints(m, P, k, f, nn, fmt::format("B{}", k + 1));
    for (int i = 0; i <= k; ++i) B[i][k] = B[k][i] = t[i];
  }
  for (int j = 0; j < n; ++j) {
    const int r = m.rotor_index[j];
    if (r < 0) continue;
    P.block(fmt::format("rotor of joint {}", j + 1));
    const ex kr = m.desc.joints[j].rotor->gear_ratio, Im = m.theta[r];
    B[j][j] += kr * kr * Im;
    if (j == 0) continue;
    std::vector<ex> t = transport_to_joints(m, P, j - 1, zero3(), (kr * Im) * m.joints[j].rotor_axis, fmt::format("Br{}", j + 1));
    for (int i = 0; i < j; ++i) B[i][j] += t[i], B[j][i] += t[i];
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) P.output(fmt::format("B[{}]", i * n + j), B[i][j], fmt::format("row {}, column {}", i + 1, j + 1));
  out.programs["mass_matrix"] = P.take();
}

}  // namespace dynreg::gen
