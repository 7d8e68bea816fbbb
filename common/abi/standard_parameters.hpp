#pragma once
// The order of the standard parameters theta, the one fact every room relies on (README,
// "Standard parameters"): for link i (0-based) its ten inertial parameters at
// theta[per_link * i + component], then the rotor inertias I_m in joint order, then per joint f_v
// and f_c where the robot file declares them. The generator builds theta in this order
// (generator/model/model.cpp); what each theta_k of a robot is, rotors and friction included, is
// generated data: RobotModel::standard_parameter_layout.
namespace dynreg::theta_layout {

constexpr int per_link = 10;
// First moments m*c and inertia tensor elements (I_xy = -int xy dm) about the link's reference point.
enum Component : int { m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz };
constexpr const char* component_names[per_link] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

// Index of the first inertial parameter of link `link` (0-based), and of one of them.
constexpr int link_offset(int link) { return per_link * link; }
constexpr int index(int link, Component c) { return per_link * link + c; }
// The number of inertial parameters of n links: the index of the first rotor or friction parameter.
constexpr int inertial_count(int links) { return per_link * links; }

}  // namespace dynreg::theta_layout
