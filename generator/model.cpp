// Stage 2: model. Symbols, the standard-parameter ordering and exact frames.
#include "model.hpp"

#include <cmath>

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Rotation about z by an angle whose sine and cosine are given.
matrix rot_z(const ex& s, const ex& c) { return matrix(3, 3, GiNaC::lst{c, -s, 0, s, c, 0, 0, 0, 1}); }
matrix rot_x(const ex& beta) {
  ex s, c;
  exact_sin_cos(beta, s, c);
  return matrix(3, 3, GiNaC::lst{1, 0, 0, 0, c, -s, 0, s, c});
}

// beta modulo 2 pi is exactly 0 (returns 0), exactly pi (returns 1), or neither (-1).
int multiple_of_pi(const ex& beta) {
  ex r = (beta / GiNaC::Pi).normal();
  if (!GiNaC::is_a<GiNaC::numeric>(r) || !GiNaC::ex_to<GiNaC::numeric>(r).is_integer()) return -1;
  return GiNaC::ex_to<GiNaC::numeric>(r).is_even() ? 0 : 1;
}

// R = Q * Rz(psi) * Rx(beta), psi = sum_j coeff_j q_j + offset: the orientation of a chain whose
// trailing revolute axes are all parallel (folded into psi).
struct PendingRotation {
  matrix Q = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));
  std::vector<int> coeff;
  ex offset = 0;
  ex beta = 0;
};

}  // namespace

void exact_sin_cos(const ex& angle, ex& s, ex& c) {
  s = GiNaC::sin(angle);
  c = GiNaC::cos(angle);
  auto opaque = [](const ex& e) { return e.has(GiNaC::sin(GiNaC::wild())) || e.has(GiNaC::cos(GiNaC::wild())); };
  if (!opaque(s) && !opaque(c)) return;
  // t as the exact rational value of the double nearest to tan(angle/2).
  double t = std::tan(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(angle)).to_double() / 2);
  int e2 = 0;
  double mant = std::frexp(t, &e2);  // t = mant * 2^e2, |mant| in [0.5, 1)
  long long mi = static_cast<long long>(std::ldexp(mant, 53));
  GiNaC::numeric tr = GiNaC::numeric(static_cast<long>(mi)) * GiNaC::pow(GiNaC::numeric(2), GiNaC::numeric(e2 - 53));
  s = 2 * tr / (1 + tr * tr);
  c = (1 - tr * tr) / (1 + tr * tr);
}

GiNaC::ex Model::dq(const ex& f, int j) const {
  ex r = 0;
  for (const auto& a : angles) {
    if (a.coeff[j] == 0) continue;
    r += a.coeff[j] * (a.c * f.diff(a.s) - a.s * f.diff(a.c));
  }
  if (desc.joints[j].type == JointType::prismatic) r += f.diff(q[j]);
  return r;
}

namespace {
struct ReduceSquares : public GiNaC::map_function {
  const std::vector<AngleVar>& angles;
  explicit ReduceSquares(const std::vector<AngleVar>& a) : angles(a) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e)) {
      for (const auto& a : angles) {
        if (e.op(0).is_equal(a.s) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
          GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
          if (k.is_integer() && k >= 2) {
            long kk = k.to_long();
            return GiNaC::pow(a.s, kk % 2) * GiNaC::pow(1 - GiNaC::pow(a.c, 2), kk / 2);
          }
        }
      }
      return e;
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) return e.map(*this);
    return e;
  }
};
}  // namespace

GiNaC::ex Model::canon(const ex& f) const {
  ReduceSquares rs(angles);
  ex e = f.expand();
  ex r = rs(e);
  return r.is_equal(e) ? e : r.expand();
}

GiNaC::lst Model::variables() const {
  GiNaC::lst v;
  for (const auto& a : angles) v.append(a.s), v.append(a.c);
  for (int j = 0; j < n; ++j) v.append(q[j]);
  for (int j = 0; j < n; ++j) v.append(qd[j]);
  for (int j = 0; j < n; ++j) v.append(qdd[j]);
  for (int j = 0; j < n; ++j) v.append(sigma[j]);
  for (int j = 0; j < n; ++j) v.append(sigmad[j]);
  for (int j = 0; j < n; ++j) v.append(sgn[j]);
  return v;
}

bool Model::is_constant(const ex& f) const {
  for (const auto& v : variables())
    if (f.has(v)) return false;
  return true;
}

Model build_model(const RobotDescription& desc) {
  Model m;
  m.desc = desc;
  m.name = desc.name;
  m.n = static_cast<int>(desc.joints.size());
  const int n = m.n;
  for (int j = 0; j < n; ++j) {
    std::string k = std::to_string(j + 1);
    m.q.emplace_back("q" + k);
    m.qd.emplace_back("qd" + k);
    m.qdd.emplace_back("qdd" + k);
    m.sigma.emplace_back("sigma" + k);
    m.sigmad.emplace_back("sigmad" + k);
  }
  static const char* pnames[10] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
  for (int i = 1; i <= n; ++i)
    for (auto pn : pnames) m.theta_names.push_back(std::string(pn) + std::to_string(i));
  m.rotor_index.assign(n, -1);
  for (int j = 0; j < n; ++j)
    if (desc.joints[j].rotor) {
      m.rotor_index[j] = static_cast<int>(m.theta_names.size());
      m.theta_names.push_back("Im" + std::to_string(j + 1));
    }
  m.viscous_index.assign(n, -1);
  m.coulomb_index.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    if (desc.joints[j].viscous) {
      m.viscous_index[j] = static_cast<int>(m.theta_names.size());
      m.theta_names.push_back("fv" + std::to_string(j + 1));
    }
    if (desc.joints[j].coulomb) {
      m.coulomb_index[j] = static_cast<int>(m.theta_names.size());
      m.theta_names.push_back("fc" + std::to_string(j + 1));
    }
  }
  for (int j = 0; j < n; ++j) m.sgn.emplace_back("sgn" + std::to_string(j + 1));
  for (const auto& nm : m.theta_names) m.theta.emplace_back(nm);

  // Angle variables are created on demand, one per distinct coefficient vector.
  auto angle_of = [&](const std::vector<int>& coeff) -> const AngleVar& {
    for (const auto& a : m.angles)
      if (a.coeff == coeff) return a;
    std::string idx;
    for (int j = 0; j < n; ++j)
      if (coeff[j] != 0) idx += std::to_string(j + 1);
    AngleVar a{GiNaC::realsymbol("s" + idx), GiNaC::realsymbol("c" + idx), coeff};
    m.angles.push_back(a);
    return m.angles.back();
  };
  auto materialize = [&](const PendingRotation& pr) -> matrix {
    bool any = false;
    for (int c : pr.coeff) any = any || c != 0;
    ex s, c;
    if (any) {
      const AngleVar& a = angle_of(pr.coeff);
      ex so, co;
      exact_sin_cos(pr.offset, so, co);
      s = a.s * co + a.c * so;
      c = a.c * co - a.s * so;
    } else {
      exact_sin_cos(pr.offset, s, c);
    }
    matrix R = pr.Q.mul(rot_z(s, c)).mul(rot_x(pr.beta));
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned k = 0; k < 3; ++k) R(r, k) = m.canon(R(r, k));
    return R;
  };

  PendingRotation pr;
  pr.coeff.assign(n, 0);
  // Applies Rz(psi) with psi = coeff_j q_j + offset on the right of the pending rotation.
  auto apply_rz = [&](int joint, const ex& offset) {
    int k = multiple_of_pi(pr.beta);
    if (k < 0) {
      pr.Q = materialize(pr);
      pr.coeff.assign(n, 0);
      pr.offset = 0;
      pr.beta = 0;
      k = 0;
    }
    int sgn = k == 0 ? 1 : -1;  // Rx(pi) Rz(t) = Rz(-t) Rx(pi)
    if (joint >= 0) pr.coeff[joint] += sgn;
    pr.offset += sgn * offset;
  };

  m.frames.resize(n + 1);
  m.frames[0].R = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));
  m.frames[0].p = matrix(3, 1);
  m.axis_point.resize(n);
  m.axis_dir.resize(n);
  auto col = [](const matrix& R, int c) { return matrix(3, 1, GiNaC::lst{R(0, c), R(1, c), R(2, c)}); };
  for (int i = 1; i <= n; ++i) {
    const JointDesc& jd = desc.joints[i - 1];
    const bool rev = jd.type == JointType::revolute;
    const Frame& prev = m.frames[i - 1];
    Frame& f = m.frames[i];
    ex dvar = rev ? jd.d : ex(m.q[i - 1]) + jd.d;
    if (desc.convention == Convention::standard_dh) {
      // A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); joint i moves about z_{i-1} through o_{i-1}.
      m.axis_point[i - 1] = prev.p;
      m.axis_dir[i - 1] = col(prev.R, 2);
      apply_rz(rev ? i - 1 : -1, jd.theta);
      pr.beta += jd.alpha;
      f.R = materialize(pr);
      matrix x = col(f.R, 0), zprev = col(prev.R, 2);
      for (int r = 0; r < 3; ++r) f.p(r, 0) = m.canon(prev.p(r, 0) + dvar * zprev(r, 0) + jd.a * x(r, 0));
    } else {
      // Modified DH (Craig): A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i), where the
      // robot file gives a_{i-1}, alpha_{i-1} on joint i. Joint i moves about z_i through o_i.
      matrix xprev = col(prev.R, 0);
      pr.beta += jd.alpha;
      apply_rz(rev ? i - 1 : -1, jd.theta);
      f.R = materialize(pr);
      matrix z = col(f.R, 2);
      for (int r = 0; r < 3; ++r) f.p(r, 0) = m.canon(prev.p(r, 0) + jd.a * xprev(r, 0) + dvar * z(r, 0));
      matrix pa(3, 1);
      for (int r = 0; r < 3; ++r) pa(r, 0) = m.canon(prev.p(r, 0) + jd.a * xprev(r, 0));
      m.axis_point[i - 1] = pa;
      m.axis_dir[i - 1] = z;
    }
  }
  return m;
}

GiNaC::matrix reference_point(const Model& m, int link) {
  if (m.desc.reference == InertialReference::own_frame) return m.frames[link].p;
  return m.frames[link - 1].p;
}

std::vector<GiNaC::ex> nominal_standard_parameters(const Model& m, bool* complete) {
  std::vector<ex> th(m.N(), ex(0));
  bool all = true;
  for (int i = 1; i <= m.n; ++i) {
    const JointDesc& jd = m.desc.joints[i - 1];
    if (!jd.inertial) {
      all = false;
      continue;
    }
    const InertialData& d = *jd.inertial;
    // Reference point in frame-i coordinates (constant: checked when the model is derived).
    matrix pref = reference_point(m, i), pi = m.frames[i].p, R = m.frames[i].R;
    ex r[3];
    for (int k = 0; k < 3; ++k) {
      ex o = 0;
      for (int l = 0; l < 3; ++l) o += R(l, k) * (pref(l, 0) - pi(l, 0));
      r[k] = d.com[k] - m.canon(o);
    }
    const ex& mass = d.mass;
    ex* t = &th[10 * (i - 1)];
    t[0] = mass;
    t[1] = mass * r[0], t[2] = mass * r[1], t[3] = mass * r[2];
    // Parallel-axis theorem for tensor elements (I_xy = -int xy dm).
    t[4] = d.inertia[0] + mass * (r[1] * r[1] + r[2] * r[2]);
    t[5] = d.inertia[3] - mass * r[0] * r[1];
    t[6] = d.inertia[4] - mass * r[0] * r[2];
    t[7] = d.inertia[1] + mass * (r[0] * r[0] + r[2] * r[2]);
    t[8] = d.inertia[5] - mass * r[1] * r[2];
    t[9] = d.inertia[2] + mass * (r[0] * r[0] + r[1] * r[1]);
    for (int k = 0; k < 10; ++k) t[k] = t[k].expand();
  }
  for (int j = 0; j < m.n; ++j) {
    if (m.rotor_index[j] < 0) continue;
    const auto& rt = *m.desc.joints[j].rotor;
    if (rt.inertia) th[m.rotor_index[j]] = *rt.inertia;
    else all = false;
  }
  for (int j = 0; j < m.n; ++j) {
    if (m.viscous_index[j] >= 0) th[m.viscous_index[j]] = *m.desc.joints[j].viscous;
    if (m.coulomb_index[j] >= 0) th[m.coulomb_index[j]] = *m.desc.joints[j].coulomb;
  }
  if (complete) *complete = all;
  return th;
}

}  // namespace dynreg::gen
