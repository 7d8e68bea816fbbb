// Stage 3b: the inverse-dynamics regressor by recursive Newton-Euler, as a straight-line program.
#include "derive_ne.hpp"

#include <array>

namespace dynreg::gen {

using GiNaC::ex;
using V3 = std::array<ex, 3>;

namespace {

class Program {
 public:
  explicit Program(StraightLineProgram& out) : out_(out) {}
  // Names a non-trivial intermediate quantity; numbers and (signed, scaled) symbols stay inline.
  ex let(const ex& e0) {
    ex e = e0.expand();
    if (trivial(e)) return e;
    GiNaC::realsymbol t("ne" + std::to_string(out_.steps.size()));
    out_.steps.emplace_back(t, e);
    return t;
  }
  V3 let(const V3& v) { return {let(v[0]), let(v[1]), let(v[2])}; }

 private:
  static bool trivial(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return true;
    if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2)
      return (GiNaC::is_a<GiNaC::numeric>(e.op(0)) && GiNaC::is_a<GiNaC::symbol>(e.op(1))) ||
             (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::is_a<GiNaC::symbol>(e.op(0)));
    return false;
  }
  StraightLineProgram& out_;
};

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 scale(const ex& s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
using M3 = std::array<ex, 9>;  // row-major
V3 mul(const M3& R, const V3& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}
V3 tmul(const M3& R, const V3& v) {  // R^T v
  return {R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
          R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
}

}  // namespace

bool derive_regressor_newton_euler(const Model& m, const Dynamics& dyn, const BaseParameters& bp, bool slotine_li,
                                   bool standard, StraightLineProgram& out) {
  const bool mdh = m.desc.convention == Convention::modified_dh;
  const bool prev = m.desc.reference == InertialReference::previous_frame;
  if (mdh && prev) return false;
  const int n = m.n, p = bp.p();
  out = StraightLineProgram{};
  Program P(out);

  // Local transform of each joint: frame j in frame j-1 (R_j, and p_j = o_j - o_{j-1} there).
  std::vector<M3> R(n);
  std::vector<V3> pvec(n), r(n);  // r = R^T p (the same vector in frame-j axes)
  for (int j = 0; j < n; ++j) {
    const JointDesc& jd = m.desc.joints[j];
    ex ct, st;
    ex off = jd.theta;
    if (jd.type == JointType::revolute) {
      std::vector<int> e(n, 0);
      e[j] = 1;
      ex s, c;
      bool found = false;
      for (const auto& a : m.angles)
        if (a.coeff == e) s = a.s, c = a.c, found = true;
      if (!found) {
        GiNaC::realsymbol ss("s" + std::to_string(j + 1)), cc("c" + std::to_string(j + 1));
        std::vector<std::pair<int, std::string>> ang{{1, "q[" + std::to_string(j) + "]"}};
        out.trig.push_back(CodeVar{ss, CodeVar::sine, "s" + std::to_string(j + 1), ang});
        out.trig.push_back(CodeVar{cc, CodeVar::cosine, "c" + std::to_string(j + 1), ang});
        s = ss, c = cc;
      }
      ex so, co;
      exact_sin_cos(off, so, co);
      ct = c * co - s * so;
      st = s * co + c * so;
    } else {
      exact_sin_cos(off, st, ct);
    }
    ex d = jd.type == JointType::prismatic ? ex(m.q[j]) + jd.d : jd.d;
    ex ca, sa;
    exact_sin_cos(jd.alpha, sa, ca);
    if (!mdh) {
      R[j] = {ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca};
      pvec[j] = {jd.a * ct, jd.a * st, d};
    } else {
      R[j] = {ct, -st, 0, ca * st, ca * ct, -sa, sa * st, sa * ct, ca};
      pvec[j] = {jd.a, -sa * d, ca * d};
    }
    r[j] = P.let(tmul(R[j], pvec[j]));
  }

  // Forward recursion for one "state": joint velocities u, accelerations ud, with or without
  // gravity. Gives each link's angular velocity, angular acceleration and the acceleration of
  // its inertial reference point (minus gravity), in link-frame axes.
  struct LinkMotion {
    std::vector<V3> W, DW, Aref;
  };
  auto forward = [&](const std::vector<ex>& u, const std::vector<ex>& ud, bool gravity) {
    V3 w{0, 0, 0}, dw{0, 0, 0};
    V3 a{0, 0, 0};
    if (gravity) a = {-m.desc.gravity[0], -m.desc.gravity[1], -m.desc.gravity[2]};  // base acceleration = -g0
    LinkMotion lm{std::vector<V3>(n), std::vector<V3>(n), std::vector<V3>(n)};
    const V3 ez{0, 0, 1};
    for (int j = 0; j < n; ++j) {
      const bool rev = m.desc.joints[j].type == JointType::revolute;
      const ex qd = P.let(u[j]), qdd = P.let(ud[j]);
      V3 wn, dwn, an;
      if (!mdh) {
        V3 a_prev_in_j = P.let(tmul(R[j], a));
        if (rev) {
          wn = P.let(tmul(R[j], add(w, scale(qd, ez))));
          dwn = P.let(tmul(R[j], add(add(dw, scale(qdd, ez)), scale(qd, cross(w, ez)))));
          an = a_prev_in_j;
        } else {
          wn = P.let(tmul(R[j], w));
          dwn = P.let(tmul(R[j], dw));
          V3 zj = tmul(R[j], ez);
          an = add(add(a_prev_in_j, scale(qdd, zj)), scale(2 * qd, cross(wn, zj)));
        }
        an = P.let(add(add(an, cross(dwn, r[j])), cross(wn, cross(wn, r[j]))));
        lm.Aref[j] = prev ? a_prev_in_j : an;
      } else {
        V3 wp = P.let(tmul(R[j], w));
        V3 ap = tmul(R[j], add(add(a, cross(dw, pvec[j])), cross(w, cross(w, pvec[j]))));
        if (rev) {
          wn = P.let(add(wp, scale(qd, ez)));
          dwn = P.let(add(add(tmul(R[j], dw), scale(qd, cross(wp, ez))), scale(qdd, ez)));
          an = P.let(ap);
        } else {
          wn = wp;
          dwn = P.let(tmul(R[j], dw));
          an = P.let(add(add(ap, scale(2 * qd, cross(wn, ez))), scale(qdd, ez)));
        }
        lm.Aref[j] = an;
      }
      lm.W[j] = wn, lm.DW[j] = dwn;
      w = wn, dw = dwn, a = an;
    }
    return lm;
  };
  // Inverse dynamics: one state (qd, qdd, gravity). Slotine-Li with C from the Christoffel
  // symbols: C(q, qd) sigma is the symmetric bilinear form Gamma(qd, sigma) of the Coriolis
  // vector c(q, v) = C(q, v) v, which is quadratic in v, so by polarization
  //   Gamma(qd, sigma) = 1/4 [c(qd + sigma) - c(qd - sigma)],
  // and B sigmad + C sigma + g = NE(q; 0, sigmad, gravity) + 1/4 NE(q; qd + sigma, 0)
  //                                                      - 1/4 NE(q; qd - sigma, 0).
  std::vector<std::pair<ex, LinkMotion>> states;
  std::vector<ex> zero(n, ex(0));
  if (!slotine_li) {
    states.emplace_back(1, forward(std::vector<ex>(m.qd.begin(), m.qd.end()), std::vector<ex>(m.qdd.begin(), m.qdd.end()), true));
  } else {
    std::vector<ex> up(n), um(n);
    for (int j = 0; j < n; ++j) up[j] = m.qd[j] + m.sigma[j], um[j] = m.qd[j] - m.sigma[j];
    states.emplace_back(1, forward(zero, std::vector<ex>(m.sigmad.begin(), m.sigmad.end()), true));
    states.emplace_back(GiNaC::numeric(1, 4), forward(up, zero, false));
    states.emplace_back(GiNaC::numeric(-1, 4), forward(um, zero, false));
  }

  // Which standard columns are needed (the leads of the base set, link parameters only).
  const int N = m.N();
  GiNaC::matrix Ystd(n, N);
  std::vector<char> need(N, 0);
  for (int j : bp.lead) need[j] = 1;
  if (standard) need.assign(N, 1);
  for (int col = 10 * n; col < N; ++col)
    for (int i = 0; i < n; ++i) Ystd(i, col) = slotine_li ? dyn.Y_std(i, col) : dyn.Y_std_id(i, col);  // rotors, friction

  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < 10; ++k) {
      const int col = 10 * j + k;
      if (!need[col]) continue;
      V3 f{0, 0, 0}, nn{0, 0, 0};
      for (const auto& [weight, lm] : states) {
      const V3 &wv = lm.W[j], &dv = lm.DW[j], &av = lm.Aref[j];
      V3 fs{0, 0, 0}, ns{0, 0, 0};
      if (k == 0) {
        fs = av;
      } else if (k <= 3) {
        V3 e{0, 0, 0};
        e[k - 1] = 1;
        fs = add(cross(dv, e), cross(wv, cross(wv, e)));
        ns = cross(e, av);
      } else {
        // Unit inertia tensors in the order Ixx, Ixy, Ixz, Iyy, Iyz, Izz.
        static const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
        int u = ij[k - 4][0], v = ij[k - 4][1];
        auto Iv = [&](const V3& x) {
          V3 y{0, 0, 0};
          y[u] = y[u] + x[v];
          if (u != v) y[v] = y[v] + x[u];
          return y;
        };
        ns = add(Iv(dv), cross(wv, Iv(wv)));
      }
      f = add(f, scale(weight, fs));
      nn = add(nn, scale(weight, ns));
      }
      f = P.let(f);
      nn = P.let(nn);
      // Transport toward the base, collecting each joint's axis component.
      int frame = j + 1;  // the wrench is about o_j (frame index j+1 in 1-based frames) ...
      if (!mdh && prev) {
        // ... or about o_{j-1} (the reference point), directly in frame j-1's axes.
        f = P.let(mul(R[j], f));
        nn = P.let(mul(R[j], nn));
        frame = j;
      }
      for (;;) {
        // At frame `frame` (point o_frame): SDH joint frame+1 has its axis z_frame here;
        // MDH joint `frame` does.
        int joint = mdh ? frame - 1 : frame;  // 0-based joint index whose axis passes here
        if (joint >= 0 && joint <= j && !(mdh && frame == 0)) {
          bool rv = m.desc.joints[joint].type == JointType::revolute;
          Ystd(joint, col) = rv ? nn[2] : f[2];
        }
        if (frame == 0 || (mdh && frame == 1)) break;
        const int t = frame - 1;  // transform of joint frame: frame `frame` in frame-1
        V3 f2 = P.let(mul(R[t], f));
        V3 n2 = P.let(add(mul(R[t], nn), cross(pvec[t], f2)));
        f = f2, nn = n2, frame -= 1;
      }
    }
  }
  if (standard) {
    out.outputs = Ystd;
    return true;
  }
  out.outputs = GiNaC::matrix(n, p);
  for (int d = 0; d < p; ++d)
    for (int i = 0; i < n; ++i) {
      ex y = 0;
      for (size_t k = 0; k < bp.lead.size(); ++k) {
        ex wgt = bp.Minv(k, d);
        if (!wgt.is_zero()) y += wgt * Ystd(i, bp.lead[k]);
      }
      out.outputs(i, d) = y.expand();
    }
  return true;
}

}  // namespace dynreg::gen
