#pragma once
// Physical consistency of inertial data, for every reader.
#include <ginac/ginac.h>

#include <vector>

namespace dynreg::gen {

// Whether the inertia tensor about the centre of mass (Ixx, Iyy, Izz, Ixy, Ixz, Iyz, tensor
// elements) is positive semidefinite: exact for rationals.
bool inertia_psd(const std::vector<GiNaC::ex>& I);
// Whether the moments satisfy Ixx + Iyy >= Izz and the other two triangle inequalities (every
// real body's do; a violation is worth a warning, not an error: published data have them).
bool inertia_triangle_inequality(const std::vector<GiNaC::ex>& I);

}  // namespace dynreg::gen
