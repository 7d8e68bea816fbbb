// Exact rigid-body geometry: see exact_frames.hpp.
#include "exact_frames.hpp"
#include "exact_text.hpp"

#include <cmath>
#include <sstream>

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using exact::to_double;

// The exact rational value of a double.
numeric exact_double(double x) {
  if (x == 0) return 0;
  int e2 = 0;
  double mant = std::frexp(x, &e2);  // x = mant * 2^e2, |mant| in [0.5, 1)
  long long mi = static_cast<long long>(std::ldexp(mant, 53));
  return numeric(static_cast<long>(mi)) * GiNaC::pow(numeric(2), numeric(e2 - 53));
}

}  // namespace

void exact_sin_cos(const ex& angle, ex& s, ex& c) {
  s = GiNaC::sin(angle);
  c = GiNaC::cos(angle);
  auto opaque = [](const ex& e) { return e.has(GiNaC::sin(GiNaC::wild())) || e.has(GiNaC::cos(GiNaC::wild())); };
  if (!opaque(s) && !opaque(c)) return;
  const numeric t = exact_double(std::tan(to_double(angle) / 2));
  s = 2 * t / (1 + t * t);
  c = (1 - t * t) / (1 + t * t);
}

ex snap_angle(const ex& angle, bool& snapped) {
  snapped = false;
  const double v = to_double(angle);
  const double k = std::nearbyint(v / (M_PI / 2));
  if (std::fabs(v - k * (M_PI / 2)) >= angle_snap_tolerance) return angle;
  const ex target = numeric(static_cast<long>(k)) * GiNaC::Pi / 2;
  snapped = !(angle - target).is_zero();
  return target;
}

ex snap_axis_component(const ex& x, bool& snapped) {
  snapped = false;
  const double v = to_double(x);
  for (int t : {-1, 0, 1})
    if (std::fabs(v - t) < axis_snap_tolerance) {
      snapped = !(x - t).is_zero();
      return t;
    }
  return x;
}

bool exact_unit_axis(const V3& a, V3& unit) {
  const ex n2 = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).expand();
  if ((n2 - 1).is_zero()) {
    unit = a;
    return true;
  }
  const double norm = std::sqrt(to_double(n2));
  if (!(std::fabs(norm - 1) < unit_axis_tolerance)) return false;
  // Stereographic projection from the pole -s e_k opposite the largest component: u_i =
  // a_i / (1 + s a_k), back by a_i = 2 u_i / (1 + |u|^2), a_k = s (1 - |u|^2) / (1 + |u|^2),
  // which is exactly unit for rational u.
  double d[3] = {to_double(a[0]) / norm, to_double(a[1]) / norm, to_double(a[2]) / norm};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(d[i]) > std::fabs(d[k])) k = i;
  const int s = d[k] > 0 ? 1 : -1;
  numeric u[3], uu = 0;
  for (int i = 0; i < 3; ++i)
    if (i != k) u[i] = exact_double(d[i] / (1 + s * d[k])), uu += u[i] * u[i];
  for (int i = 0; i < 3; ++i) unit[i] = i == k ? ex(s * (1 - uu) / (1 + uu)) : ex(2 * u[i] / (1 + uu));
  return true;
}

Frame identity_frame() { return Frame{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}}; }

M3 mat_mul(const M3& A, const M3& B) {
  M3 C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] = (A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j]).expand();
  return C;
}

M3 transposed(const M3& A) { return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]}; }

V3 mat_vec(const M3& A, const V3& v) {
  V3 r;
  for (int i = 0; i < 3; ++i) r[i] = (A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2]).expand();
  return r;
}

M3 rotation_rpy(const ex& roll, const ex& pitch, const ex& yaw) {
  ex sr, cr, sp, cp, sy, cy;
  exact_sin_cos(roll, sr, cr);
  exact_sin_cos(pitch, sp, cp);
  exact_sin_cos(yaw, sy, cy);
  const M3 Rz{cy, -sy, 0, sy, cy, 0, 0, 0, 1}, Ry{cp, 0, sp, 0, 1, 0, -sp, 0, cp}, Rx{1, 0, 0, 0, cr, -sr, 0, sr, cr};
  return mat_mul(Rz, mat_mul(Ry, Rx));
}

Frame compose(const Frame& a, const Frame& b) {
  V3 p = mat_vec(a.R, b.p);
  for (int i = 0; i < 3; ++i) p[i] = (p[i] + a.p[i]).expand();
  return Frame{mat_mul(a.R, b.R), p};
}

namespace {
// m (|c|^2 1 - c c^T): the inertia of a point mass m at c about the origin.
M3 point_inertia(const ex& m, const V3& c) {
  const ex cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  M3 J;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) J[3 * i + j] = (m * ((i == j ? cc : ex(0)) - c[i] * c[j])).expand();
  return J;
}
}  // namespace

MassMoments body_in_parent(const ex& m, const V3& c, const M3& Ic, const Frame& f) {
  MassMoments b;
  b.mass = m;
  V3 cp = mat_vec(f.R, c);
  for (int i = 0; i < 3; ++i) cp[i] = (cp[i] + f.p[i]).expand();
  const M3 Ir = mat_mul(f.R, mat_mul(Ic, transposed(f.R))), Jp = point_inertia(m, cp);
  for (int i = 0; i < 3; ++i) b.h[i] = (m * cp[i]).expand();
  for (int e = 0; e < 9; ++e) b.I[e] = (Ir[e] + Jp[e]).expand();
  return b;
}

MassMoments operator+(const MassMoments& a, const MassMoments& b) {
  MassMoments r;
  r.mass = (a.mass + b.mass).expand();
  for (int i = 0; i < 3; ++i) r.h[i] = (a.h[i] + b.h[i]).expand();
  for (int e = 0; e < 9; ++e) r.I[e] = (a.I[e] + b.I[e]).expand();
  return r;
}

void centre_of_mass_form(const MassMoments& b, V3& c, M3& Ic) {
  c = {0, 0, 0};
  Ic = b.I;
  if (b.mass.is_zero()) return;
  for (int i = 0; i < 3; ++i) c[i] = (b.h[i] / b.mass).expand();
  const M3 J = point_inertia(b.mass, c);
  for (int e = 0; e < 9; ++e) Ic[e] = (b.I[e] - J[e]).expand();
}

std::string exact_text(const ex& e) {
  if (GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational()) {
    const numeric& r = GiNaC::ex_to<numeric>(e);
    numeric d = r.denom();
    int twos = 0, fives = 0;
    while (GiNaC::irem(d, 2).is_zero()) d = GiNaC::iquo(d, 2), ++twos;
    while (GiNaC::irem(d, 5).is_zero()) d = GiNaC::iquo(d, 5), ++fives;
    std::ostringstream os;
    if (!(d - 1).is_zero()) {
      os << r;
      return os.str();
    }
    const int k = std::max(twos, fives);
    const numeric scaled = r * GiNaC::pow(numeric(10), numeric(k));  // an integer
    os << GiNaC::abs(scaled);
    std::string digits = os.str();
    if (k > 0) {
      if (static_cast<int>(digits.size()) <= k) digits = std::string(k + 1 - digits.size(), '0') + digits;
      digits.insert(digits.size() - k, ".");
    }
    return (r.is_negative() ? "-" : "") + digits;
  }
  const ex r = (e / GiNaC::Pi).normal();
  if (GiNaC::is_a<numeric>(r) && GiNaC::ex_to<numeric>(r).is_rational()) {  // p pi / q
    const numeric& k = GiNaC::ex_to<numeric>(r);
    const numeric p = GiNaC::abs(k.numer()), q = k.denom();
    std::ostringstream os;
    os << (k.is_negative() ? "-" : "");
    if (!(p - 1).is_zero()) os << p << "*";
    os << "pi";
    if (!(q - 1).is_zero()) os << "/" << q;
    return os.str();
  }
  std::ostringstream os;
  os << e;
  std::string s = os.str();
  for (size_t at = s.find("Pi"); at != std::string::npos; at = s.find("Pi", at)) s.replace(at, 2, "pi");
  return s;
}

}  // namespace dynreg::gen
