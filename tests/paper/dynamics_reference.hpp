#pragma once
// An independent numeric model of the SMART-3 arm for the paper tests: no regressor, no GiNaC.
//
// tau = B(q) sigmad + C(q, qd) sigma + g(q) from first principles, with the paper's conventions
// (reading-notes.md): standard DH, link i's parameters about the origin of frame i-1 in the axes
// of frame i, rotor i on link i-1, gravity (0, 0, -g).
//   * kinetic energy T(q, qd) summed link by link (v of o_{i-1} from the geometric Jacobian);
//   * B by polarization of T: B_ij = T(e_i + e_j) - T(e_i) - T(e_j), B_ii = 2 T(e_i);
//   * dB/dq_k and g = dU/dq by complex-step differentiation (exact to rounding);
//   * C_ij = sum_k 1/2 (dB_ij/dq_k + dB_ik/dq_j - dB_jk/dq_i) qd_k.
#include <array>
#include <complex>

namespace dynreg::paper::testing {
inline constexpr double kPi = 3.14159265358979323846;
}

namespace dynreg::paper::testing {

struct ArmData {
  double a2, kr1, kr2, kr3, g;
  const double* theta;  // 33 standard parameters, layout of smart3_base_parameters
  double a3 = 0.80;     // enters only the kinematics
};

template <class S>
using V3 = std::array<S, 3>;
template <class S>
using M3 = std::array<std::array<S, 3>, 3>;

template <class S>
M3<S> mul(const M3<S>& A, const M3<S>& B) {
  M3<S> C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      S s = 0.0;
      for (int k = 0; k < 3; ++k) s += A[i][k] * B[k][j];
      C[i][j] = s;
    }
  return C;
}
template <class S>
V3<S> mul(const M3<S>& A, const V3<S>& v) {
  V3<S> r{};
  for (int i = 0; i < 3; ++i) r[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
  return r;
}
template <class S>
V3<S> mulT(const M3<S>& A, const V3<S>& v) {  // A^T v
  V3<S> r{};
  for (int i = 0; i < 3; ++i) r[i] = A[0][i] * v[0] + A[1][i] * v[1] + A[2][i] * v[2];
  return r;
}
template <class S>
S dot(const V3<S>& a, const V3<S>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class S>
V3<S> add(const V3<S>& a, const V3<S>& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
template <class S>
V3<S> sub(const V3<S>& a, const V3<S>& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
template <class S>
V3<S> scale(const V3<S>& a, S s) { return {a[0] * s, a[1] * s, a[2] * s}; }

// Frames 0..3: rotation R[i] and origin o[i] in frame 0.
template <class S>
struct Frames {
  std::array<M3<S>, 4> R;
  std::array<V3<S>, 4> o;
  V3<S> z(int i) const { return {R[i][0][2], R[i][1][2], R[i][2][2]}; }
};

template <class S>
Frames<S> forward(const ArmData& d, const S q[3]) {
  using std::cos;
  using std::sin;
  const double a[3] = {0.0, d.a2, d.a3};
  const double alpha[3] = {-kPi / 2, 0.0, kPi / 2};
  Frames<S> f;
  f.R[0] = M3<S>{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  f.o[0] = V3<S>{0.0, 0.0, 0.0};
  for (int i = 0; i < 3; ++i) {
    const S c = cos(q[i]), s = sin(q[i]);
    const M3<S> Rz{{{c, -s, 0.0}, {s, c, 0.0}, {0.0, 0.0, 1.0}}};
    const double ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
    const M3<S> Rx{{{1.0, 0.0, 0.0}, {0.0, ca, -sa}, {0.0, sa, ca}}};
    const M3<S> RRz = mul(f.R[i], Rz);
    f.R[i + 1] = mul(RRz, Rx);
    f.o[i + 1] = add(f.o[i], mul(RRz, V3<S>{a[i], 0.0, 0.0}));  // d_i = 0
  }
  return f;
}

template <class S>
S kinetic_energy(const ArmData& d, const S q[3], const double qd[3]) {
  const Frames<S> f = forward(d, q);
  const double kr[3] = {d.kr1, d.kr2, d.kr3};
  S T = 0.0;
  V3<S> w{0.0, 0.0, 0.0};  // omega_{i-1}
  for (int i = 1; i <= 3; ++i) {
    // rotor i, on link i-1, spinning about z_{i-1} at kr_i*qd_i relative to it
    const S wz = dot(f.z(i - 1), w);
    const S spin = wz + kr[i - 1] * qd[i - 1];
    T += 0.5 * d.theta[29 + i] * (spin * spin - wz * wz);
    // link i about o_{i-1}
    const V3<S> wi = add(w, scale(f.z(i - 1), S(qd[i - 1])));
    V3<S> v{0.0, 0.0, 0.0};
    for (int j = 1; j < i; ++j) v = add(v, scale(cross(f.z(j - 1), sub(f.o[i - 1], f.o[j - 1])), S(qd[j - 1])));
    const double* t = d.theta + 10 * (i - 1);
    const double m = t[0];
    const V3<S> ml = mul(f.R[i], V3<S>{t[1], t[2], t[3]});
    const M3<S> I{{{t[4], t[5], t[6]}, {t[5], t[7], t[8]}, {t[6], t[8], t[9]}}};
    const V3<S> wl = mulT(f.R[i], wi);  // in the axes of frame i
    T += 0.5 * m * dot(v, v) + dot(v, cross(wi, ml)) + 0.5 * dot(wl, mul(I, wl));
    w = wi;
  }
  return T;
}

template <class S>
S potential_energy(const ArmData& d, const S q[3]) {
  const Frames<S> f = forward(d, q);
  S U = 0.0;
  for (int i = 1; i <= 3; ++i) {
    const double* t = d.theta + 10 * (i - 1);
    const V3<S> ml = mul(f.R[i], V3<S>{t[1], t[2], t[3]});
    U += d.g * (t[0] * f.o[i - 1][2] + ml[2]);  // -m g0.p_C with g0 = (0, 0, -g)
  }
  return U;
}

template <class S>
M3<S> mass_matrix(const ArmData& d, const S q[3]) {
  M3<S> B{};
  S Te[3];
  for (int i = 0; i < 3; ++i) {
    double e[3] = {0, 0, 0};
    e[i] = 1;
    Te[i] = kinetic_energy(d, q, e);
    B[i][i] = 2.0 * Te[i];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      double e[3] = {0, 0, 0};
      e[i] = 1;
      e[j] = 1;
      B[i][j] = B[j][i] = kinetic_energy(d, q, e) - Te[i] - Te[j];
    }
  return B;
}

// tau = B sigmad + C sigma + g, plus B, C, g themselves.
struct Dynamics {
  double B[3][3], C[3][3], g[3], tau[3];
};

inline Dynamics reference_dynamics(const ArmData& d, const double q[3], const double qd[3], const double sigma[3],
                                   const double sigmad[3]) {
  using cd = std::complex<double>;
  constexpr double h = 1e-30;
  Dynamics out{};
  double dB[3][3][3];  // dB[k][i][j] = dB_ij/dq_k
  for (int k = 0; k < 3; ++k) {
    cd qc[3] = {q[0], q[1], q[2]};
    qc[k] += cd(0.0, h);
    const M3<cd> Bc = mass_matrix(d, qc);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        dB[k][i][j] = Bc[i][j].imag() / h;
        if (k == 0) out.B[i][j] = Bc[i][j].real();
      }
    out.g[k] = potential_energy(d, qc).imag() / h;
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double c = 0.0;
      for (int k = 0; k < 3; ++k) c += 0.5 * (dB[k][i][j] + dB[j][i][k] - dB[i][j][k]) * qd[k];
      out.C[i][j] = c;
    }
  for (int i = 0; i < 3; ++i) {
    double t = out.g[i];
    for (int j = 0; j < 3; ++j) t += out.B[i][j] * sigmad[j] + out.C[i][j] * sigma[j];
    out.tau[i] = t;
  }
  return out;
}

}  // namespace dynreg::paper::testing
