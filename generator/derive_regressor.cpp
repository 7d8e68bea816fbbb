// Stage 3: the standard-parameter regressors by recursive Newton-Euler, one column per standard
// parameter, and the transposed product Y_std^T v by virtual power.
#include "derive.hpp"
#include "derive_motion.hpp"

#include <fmt/format.h>

namespace dynreg::gen {

using GiNaC::ex;

namespace {

std::vector<ex> as_ex(const std::vector<GiNaC::realsymbol>& s) { return std::vector<ex>(s.begin(), s.end()); }

// Forward pass of a regressor: the angular velocities for u (and w) and every link's motion.
std::vector<LinkMotion> regressor_forward(const Model& m, ProgramBuilder& P, const Rates& r) {
  P.block("angular velocities for qd");
  std::vector<V3> wu = angular_velocities(m, P, r.u, r.same() ? "w" : "wq");
  std::vector<V3> ww = wu;
  if (!r.same()) {
    P.block("angular velocities for sigma");
    ww = angular_velocities(m, P, r.w, "ws");
  }
  P.block("forward pass: angular and linear accelerations of every link");
  return forward_motion(m, P, r, wu, ww);
}

// Column `col` of the regressor: the generalized forces of one standard parameter.
std::vector<ex> column(const Model& m, ProgramBuilder& P, const Rates& r, const std::vector<LinkMotion>& lm, int col) {
  const int n = m.n;
  std::vector<ex> tau(n, ex(0));
  const std::string& name = m.theta_names[col];
  if (col < 10 * n) {
    const int k = col / 10;
    V3 f, nref;
    wrench_regressor(r, lm[k], col % 10, f, nref);
    std::vector<ex> t = transport_to_joints(m, P, k, f, moment_about_origin(m, k, f, nref), name);
    for (int j = 0; j <= k; ++j) tau[j] = t[j];
    return tau;
  }
  for (int j = 0; j < n; ++j) {
    if (m.rotor_index[j] == col) {
      V3 moment;
      ex torque;
      rotor_regressor(m, r, lm, j, moment, torque);
      if (j > 0) {
        std::vector<ex> t = transport_to_joints(m, P, j - 1, zero3(), moment, name);
        for (int i = 0; i < j; ++i) tau[i] = t[i];
      }
      tau[j] = torque;
    }
    if (m.viscous_index[j] == col) tau[j] = r.w[j];  // f_v multiplies sigma_j (qd_j in the ID form)
    if (m.coulomb_index[j] == col) tau[j] = m.sgn[j];
  }
  return tau;
}

Program regressor_program(const Model& m, const Rates& r) {
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  std::vector<LinkMotion> lm = regressor_forward(m, P, r);
  const int n = m.n, N = m.N();
  std::vector<std::vector<ex>> Y(N);
  for (int col = 0; col < N; ++col) {
    if (col < 10 * n && col % 10 == 0) P.block(fmt::format("link {}: parameter columns, backward pass", col / 10 + 1));
    if (col == 10 * n) P.block("rotor and friction columns");
    Y[col] = column(m, P, r, lm, col);
  }
  for (int i = 0; i < n; ++i)
    for (int col = 0; col < N; ++col)
      P.output(fmt::format("Y[{}]", i * N + col), Y[col][i], fmt::format("row {}, {}", i + 1, m.theta_names[col]));
  return P.take();
}

// Y_std^T v: by virtual power, sum_i v_i tau_i = sum_k (f_k . V_k + n_k . Omega_k), where (f_k,
// n_k) is link k's wrench (about its reference point) and (Omega_k, V_k) the angular velocity of
// link k and the velocity of its reference point when the joints move at rates v. So each
// column is a dot product with the velocities of one forward pass; there is no backward pass.
Program transpose_program(const Model& m, const Rates& r, const std::vector<GiNaC::realsymbol>& v) {
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  std::vector<LinkMotion> lm = regressor_forward(m, P, r);
  const int n = m.n, N = m.N();
  P.block("velocities of every link for joint rates v");
  std::vector<V3> Om(n), Vref(n);
  V3 om_prev = zero3(), vo_prev = zero3();
  for (int k = 0; k < n; ++k) {
    const JointTransform& J = m.joints[k];
    const std::string id = std::to_string(k + 1);
    V3 om = tmul(J.R, om_prev), vo;
    if (m.revolute(k)) om = om + ex(v[k]) * J.axis;
    om = let3(P, om, "Wv" + id);
    if (J.axis_at == AxisAt::parent_origin) vo = tmul(J.R, vo_prev) + cross(om, tmul(J.R, J.p));
    else vo = tmul(J.R, vo_prev + cross(om_prev, J.p));
    if (!m.revolute(k)) vo = vo + ex(v[k]) * J.axis;
    vo = let3(P, vo, "Vv" + id);
    Om[k] = om;
    Vref[k] = J.ref_is_origin ? vo : let3(P, vo + cross(om, J.ref), "Vvref" + id);
    om_prev = om, vo_prev = vo;
  }
  P.block("columns: dot products with the wrench regressors");
  for (int col = 0; col < N; ++col) {
    ex w = 0;
    if (col < 10 * n) {
      const int k = col / 10;
      V3 f, nref;
      wrench_regressor(r, lm[k], col % 10, f, nref);
      w = dot(f, Vref[k]) + dot(nref, Om[k]);
    }
    for (int j = 0; j < n; ++j) {
      if (m.rotor_index[j] == col) {
        V3 moment;
        ex torque;
        rotor_regressor(m, r, lm, j, moment, torque);
        w = torque * v[j] + (j > 0 ? dot(moment, Om[j - 1]) : ex(0));
      }
      if (m.viscous_index[j] == col) w = r.w[j] * v[j];
      if (m.coulomb_index[j] == col) w = m.sgn[j] * v[j];
    }
    P.output(fmt::format("w[{}]", col), w, m.theta_names[col]);
  }
  return P.take();
}

}  // namespace

Rates slotine_li_rates(const Model& m) {
  return Rates{as_ex(m.qd), as_ex(m.sigma), as_ex(m.sigmad), {-m.gravity[0], -m.gravity[1], -m.gravity[2]}, ""};
}

Rates inverse_dynamics_rates(const Model& m) {
  return Rates{as_ex(m.qd), as_ex(m.qd), as_ex(m.qdd), {-m.gravity[0], -m.gravity[1], -m.gravity[2]}, ""};
}

void derive_regressors(const Model& m, const ExtraInputs& in, DerivedPrograms& out) {
  out.regressor_std = regressor_program(m, slotine_li_rates(m));
  out.regressor_std_id = regressor_program(m, inverse_dynamics_rates(m));
  out.regressor_std_transpose = transpose_program(m, slotine_li_rates(m), in.v);
}

}  // namespace dynreg::gen
