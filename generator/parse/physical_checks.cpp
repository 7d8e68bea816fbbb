// Physical consistency of inertial data (physical_checks.hpp).
#include "physical_checks.hpp"
#include "exact_text.hpp"

namespace dynreg::gen {

// The inertia tensor about the centre of mass [[xx xy xz] [xy yy yz] [xz yz zz]] is positive
// semidefinite iff all seven principal minors are >= 0 (exact for rational entries; a relative
// tolerance for irrational ones, which are compared in floating point).
bool inertia_psd(const std::vector<GiNaC::ex>& I) {
  std::vector<GiNaC::numeric> v;
  bool exact = true;
  for (const auto& e : I) {
    if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) {
      v.push_back(GiNaC::ex_to<GiNaC::numeric>(e));
    } else {
      exact = false;
      v.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)));
    }
  }
  const GiNaC::numeric &xx = v[0], &yy = v[1], &zz = v[2], &xy = v[3], &xz = v[4], &yz = v[5];
  GiNaC::numeric scale = 0;
  for (const auto& x : v)
    if (GiNaC::abs(x) > scale) scale = GiNaC::abs(x);
  GiNaC::numeric tol = exact ? GiNaC::numeric(0) : GiNaC::numeric(1, 1000000000) * GiNaC::numeric(1, 1000);
  auto ok = [&](const GiNaC::numeric& minor, int order) {
    return minor >= -tol * scale.power(order);
  };
  return ok(xx, 1) && ok(yy, 1) && ok(zz, 1) && ok(xx * yy - xy * xy, 2) && ok(xx * zz - xz * xz, 2) &&
         ok(yy * zz - yz * yz, 2) &&
         ok(xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz), 3);
}

bool inertia_triangle_inequality(const std::vector<GiNaC::ex>& I) {
  auto d = [&](int k) { return exact::to_double(I[k]); };
  const double xx = d(0), yy = d(1), zz = d(2);
  return xx + yy >= zz && yy + zz >= xx && xx + zz >= yy;
}

}  // namespace dynreg::gen
