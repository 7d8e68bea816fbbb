#pragma once
// Standard (inertial) parameters of a rigid body, in the paper's convention (section 6 and the
// reading notes): mass m, first moments m·l_C = (m l_Cx, m l_Cy, m l_Cz) and inertia tensor
// elements I_xx, I_xy, I_xz, I_yy, I_yz, I_zz, all about a reference point (for link i: the
// origin of frame i−1) and in the axes of frame i. Tensor elements, so I_xy = −∫xy dm.
// Vector layout (10): m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz — the per-link block of θ.
#include <Eigen/Dense>

namespace dynreg::control {

using StandardParameters = Eigen::Matrix<double, 10, 1>;

// A rigid body of mass `mass` whose centre of mass lies at `com` and whose inertia tensor about
// the centre of mass is `inertia_about_com` (symmetric, positive semidefinite, triangle
// inequalities), both in the link's axes and relative to the reference point. Parallel-axis
// theorem: I_ref = I_com + m (|c|² 1 − c cᵀ). Throws std::invalid_argument on a non-physical body.
StandardParameters rigid_body_parameters(double mass, const Eigen::Vector3d& com,
                                         const Eigen::Matrix3d& inertia_about_com);

// Inertia tensor about the centre of mass from principal moments about axes aligned with the
// link's axes (e.g. a cylinder along z: (I_t, I_t, I_axial)).
Eigen::Matrix3d diagonal_inertia(double Ixx, double Iyy, double Izz);

// θ with `body` added to link `link` (1-based) of a robot whose θ holds 10 parameters per link
// first, then the rotor inertias. Rigid attachment: standard parameters add.
Eigen::VectorXd add_to_link(const Eigen::VectorXd& theta, int link, const StandardParameters& body);

}  // namespace dynreg::control
