#pragma once
// numeric_rnea.hpp - the general-purpose NUMERIC baseline of bench/: a recursive Newton-Euler
// inverse dynamics and the standard-parameter regressor built on the same recursion, for any
// serial chain in standard DH, evaluated from the numbers of the robot file with no symbolic
// preprocessing (the kind of algorithm a numeric library such as Pinocchio or KDL runs).
//
// Fixed-size arrays, no allocation per call, so the comparison with the generated code is
// about the algorithm, not about the heap.
//
// Conventions (the project's, see tests/oracle/numeric_dynamics.hpp for the full text):
//   * joint i (0-based) connects frame i and frame i+1 and moves about z_i; R[i] = Rz(th) Rx(al)
//     maps frame i+1 coordinates to frame i; p[i] = O_i -> O_{i+1} in frame i+1 axes =
//     (a, d sin al, d cos al).
//   * link L = i+1 carries m, h = m c, inertia tensor elements (Ixy = -int xy dm) about its
//     reference point (O_{i+1}, "own_frame", or O_i, "previous_frame"), frame-(i+1) axes.
//   * the rotor of joint k sits on link k and spins about z_k at k_r qd_k (Im k_r^2 qdd_k + ...).
//   * theta = per link (m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz), then I_m per rotor.
//
// The regressor: per link, the 6 x 10 body regressor (force and moment about O_i, frame i+1
// axes, as linear functions of that link's 10 parameters) is projected on z_i and carried down
// the chain joint by joint, as in Atkeson-An-Hollerbach / Pinocchio's joint torque regressor.
#include <cmath>
#include <cstring>

namespace dynreg::bench {

constexpr int kMaxDof = 12;

struct NumericJoint {
  bool prismatic = false;
  double a = 0, alpha = 0, d = 0, theta = 0;  // DH constants; theta (revolute) or d (prismatic) offset
  bool rotor = false;
  double gear_ratio = 1;
  double sin_alpha = 0, cos_alpha = 1;  // constants of the chain, set by NumericRobot::prepare()
};

struct NumericRobot {
  int n = 0;
  bool previous_frame = false;
  double gravity[3] = {0, 0, -9.81};
  NumericJoint joints[kMaxDof];
  int num_rotors() const {
    int r = 0;
    for (int i = 0; i < n; ++i) r += joints[i].rotor ? 1 : 0;
    return r;
  }
  int num_std() const { return 10 * n + num_rotors(); }
  // Precomputes what does not depend on the state (as any numeric library does once per model).
  void prepare() {
    for (int i = 0; i < n; ++i) joints[i].sin_alpha = std::sin(joints[i].alpha), joints[i].cos_alpha = std::cos(joints[i].alpha);
  }
};

namespace rnea_detail {

struct V3 {
  double x, y, z;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// R = Rz(th) Rx(al) = [[ct, -st ca, st sa], [st, ct ca, -ct sa], [0, sa, ca]].
struct Rot {
  double ct, st, ca, sa;
  V3 apply(V3 v) const {  // R v: frame i+1 -> frame i
    return {ct * v.x - st * (ca * v.y - sa * v.z), st * v.x + ct * (ca * v.y - sa * v.z), sa * v.y + ca * v.z};
  }
  V3 apply_t(V3 v) const {  // R^T v: frame i -> frame i+1
    const double u = ct * v.x + st * v.y, w = -st * v.x + ct * v.y;
    return {u, ca * w + sa * v.z, -sa * w + ca * v.z};
  }
};

// Forward pass: per joint i, R[i], p[i], z_i in frame i+1, and the motion of link i+1.
struct Motion {
  Rot R[kMaxDof];
  V3 p[kMaxDof], z[kMaxDof];
  V3 w[kMaxDof + 1], wd[kMaxDof + 1], acc[kMaxDof + 1], accp[kMaxDof + 1];  // index = link
};

inline void forward(const NumericRobot& r, const double* q, const double* qd, const double* qdd, Motion& m) {
  m.w[0] = {0, 0, 0};
  m.wd[0] = {0, 0, 0};
  m.acc[0] = {-r.gravity[0], -r.gravity[1], -r.gravity[2]};
  for (int i = 0; i < r.n; ++i) {
    const NumericJoint& j = r.joints[i];
    const double th = j.prismatic ? j.theta : q[i] + j.theta;
    const double d = j.prismatic ? q[i] + j.d : j.d;
    const double sa = j.sin_alpha, ca = j.cos_alpha;
    Rot R{std::cos(th), std::sin(th), ca, sa};
    m.R[i] = R;
    const V3 z{0, sa, ca};
    const V3 p{j.a, d * sa, d * ca};
    m.z[i] = z;
    m.p[i] = p;
    const V3 wp = R.apply_t(m.w[i]);
    const V3 wdp = R.apply_t(m.wd[i]);
    const V3 ap = R.apply_t(m.acc[i]);
    V3 w = wp, wd = wdp, a = ap;
    if (j.prismatic) {
      a = a + qdd[i] * z + (2.0 * qd[i]) * cross(wp, z);
    } else {
      w = wp + qd[i] * z;
      wd = wdp + qdd[i] * z + qd[i] * cross(wp, z);
    }
    a = a + cross(wd, p) + cross(w, cross(w, p));
    m.w[i + 1] = w;
    m.wd[i + 1] = wd;
    m.acc[i + 1] = a;
    m.accp[i + 1] = ap;
  }
}

}  // namespace rnea_detail

// tau = B(q) qdd + C(q, qd) qd + g(q) from the standard parameters theta (num_std entries).
inline void rnea_tau(const NumericRobot& r, const double* q, const double* qd, const double* qdd,
                     const double* theta, double* tau) {
  using namespace rnea_detail;
  Motion m;
  forward(r, q, qd, qdd, m);
  int rotor_col[kMaxDof];
  for (int i = 0, c = 10 * r.n; i < r.n; ++i) rotor_col[i] = r.joints[i].rotor ? c++ : -1;
  V3 f_next{0, 0, 0}, n_next{0, 0, 0};  // wrench of links i+2.. on link i+1, frame i+2, about O_{i+1}
  for (int i = r.n - 1; i >= 0; --i) {
    const int L = i + 1;
    const double* th = theta + 10 * i;
    const V3 h{th[1], th[2], th[3]};
    const V3 w = m.w[L], wd = m.wd[L];
    const V3 aP = r.previous_frame ? m.accp[L] : m.acc[L];
    auto I = [&](V3 v) -> V3 {
      return {th[4] * v.x + th[5] * v.y + th[6] * v.z, th[5] * v.x + th[7] * v.y + th[8] * v.z,
              th[6] * v.x + th[8] * v.y + th[9] * v.z};
    };
    V3 F = th[0] * aP + cross(wd, h) + cross(w, cross(w, h));
    V3 N = I(wd) + cross(w, I(w)) + cross(h, aP);
    if (!r.previous_frame) N = N + cross(m.p[i], F);
    if (L < r.n && r.joints[L].rotor) {  // the rotor of joint L rides on link L
      const double k = theta[rotor_col[L]] * r.joints[L].gear_ratio;
      N = N + k * (qdd[L] * V3{0, 0, 1} + qd[L] * cross(w, V3{0, 0, 1}));
    }
    if (L < r.n) {
      const V3 fn = m.R[L].apply(f_next);
      F = F + fn;
      N = N + m.R[L].apply(n_next) + cross(m.p[i], fn);
    }
    tau[i] = r.joints[i].prismatic ? dot(F, m.z[i]) : dot(N, m.z[i]);
    if (r.joints[i].rotor) {
      const double kr = r.joints[i].gear_ratio;
      tau[i] += theta[rotor_col[i]] * kr * (m.wd[i].z + kr * qdd[i]);
    }
    f_next = F;
    n_next = N;
  }
}

// Y_std (n x num_std, row-major, fully written): tau = Y_std theta for every theta.
inline void rnea_regressor_std(const NumericRobot& r, const double* q, const double* qd, const double* qdd,
                               double* Y) {
  using namespace rnea_detail;
  const int n = r.n, N = r.num_std();
  std::memset(Y, 0, sizeof(double) * static_cast<size_t>(n) * static_cast<size_t>(N));
  Motion m;
  forward(r, q, qd, qdd, m);

  for (int i = 0; i < n; ++i) {
    const int L = i + 1;
    const V3 w = m.w[L], wd = m.wd[L];
    const V3 aP = r.previous_frame ? m.accp[L] : m.acc[L];
    // Body regressor of link L: force F_k and moment N_k (about the reference point), k = 0..9.
    V3 F[10], Nm[10];
    F[0] = aP;
    Nm[0] = {0, 0, 0};
    const V3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int k = 0; k < 3; ++k) {
      F[1 + k] = cross(wd, e[k]) + cross(w, cross(w, e[k]));
      Nm[1 + k] = cross(e[k], aP);
    }
    // I v for the six tensor elements (Ixx, Ixy, Ixz, Iyy, Iyz, Izz): L(wd) + w x L(w).
    const V3 Lwd[6] = {{wd.x, 0, 0}, {wd.y, wd.x, 0}, {wd.z, 0, wd.x}, {0, wd.y, 0}, {0, wd.z, wd.y}, {0, 0, wd.z}};
    const V3 Lw[6] = {{w.x, 0, 0}, {w.y, w.x, 0}, {w.z, 0, w.x}, {0, w.y, 0}, {0, w.z, w.y}, {0, 0, w.z}};
    for (int k = 0; k < 6; ++k) {
      F[4 + k] = {0, 0, 0};
      Nm[4 + k] = Lwd[k] + cross(w, Lw[k]);
    }
    if (!r.previous_frame)  // moment about O_i instead of O_{i+1}
      for (int k = 0; k < 4; ++k) Nm[k] = Nm[k] + cross(m.p[i], F[k]);
    // Carry the ten wrenches down the chain: joint j = i, i-1, ..., 0.
    const int col = 10 * i;
    for (int j = i;; --j) {
      const V3 z = m.z[j];
      const bool pr = r.joints[j].prismatic;
      for (int k = 0; k < 10; ++k) Y[j * N + col + k] = pr ? dot(F[k], z) : dot(Nm[k], z);
      if (j == 0) break;
      const Rot& R = m.R[j];
      const V3 pp = m.p[j - 1];
      for (int k = 0; k < 4; ++k) {
        F[k] = R.apply(F[k]);
        Nm[k] = R.apply(Nm[k]) + cross(pp, F[k]);
      }
      for (int k = 4; k < 10; ++k) Nm[k] = R.apply(Nm[k]);  // pure couples: no force to carry
    }
  }

  // Rotors: the rotor of joint k adds kr (wd_k . z_k + kr qdd_k) to tau_k and the pure couple
  // kr (qdd_k z_k + qd_k w_k x z_k) to link k (the link it is mounted on).
  for (int k = 0, c = 10 * n; k < n; ++k) {
    if (!r.joints[k].rotor) continue;
    const double kr = r.joints[k].gear_ratio;
    Y[k * N + c] = kr * (m.wd[k].z + kr * qdd[k]);
    V3 C = kr * (qdd[k] * V3{0, 0, 1} + qd[k] * cross(m.w[k], V3{0, 0, 1}));
    for (int j = k - 1; j >= 0; --j) {
      if (!r.joints[j].prismatic) Y[j * N + c] = dot(C, m.z[j]);
      if (j > 0) C = m.R[j].apply(C);
    }
    ++c;
  }
}

}  // namespace dynreg::bench
