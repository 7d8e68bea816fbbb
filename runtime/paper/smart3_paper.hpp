#pragma once
// The paper's hand-written regressor of the COMAU SMART-3 (first three joints), transcribed
// entry by entry from the OCR in shared/paper/paper-scan.txt, and its errata.
//
// Conventions (shared/paper/reading-notes.md): standard DH, link 1 (0, -pi/2, 0, q1),
// link 2 (a2, 0, 0, q2), link 3 (a3, +pi/2, 0, q3); gravity g0 = (0, 0, -g), g > 0; inertial
// parameters of augmented link i about the origin of frame i-1, in the axes of frame i; rotor i
// on link i-1. Dynamics in the Slotine-Li form
//     tau = B(q) sigmad + C(q, qd) sigma + g(q) = Y(q, qd, sigma, sigmad) pi,
// with C from the Christoffel symbols. a3 enters only the kinematics, never Y.
//
// Nothing here depends on GiNaC or on the generated code; see docs/errata.md.
namespace dynreg::paper {

struct Smart3Constants {
  double a2, kr1, kr2, kr3, g;  // g > 0, gravity along -z0
};

enum class Form {
  corrected,   // the derivation (the paper with every erratum fixed)
  as_printed,  // the paper as printed (as read from the OCR, see docs/errata.md)
};

// Y row-major 3x16, Y[(row-1)*16 + (col-1)], columns = the paper's pi1..pi16.
void smart3_regressor(const Smart3Constants& k, const double q[3], const double qd[3], const double sigma[3],
                      const double sigmad[3], double Y[48], Form form = Form::corrected);

// Standard parameters theta (33): for link i = 1, 2, 3 (offset 10*(i-1)):
//   m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz
// (mx = m*lC_x etc. first moments; inertia tensor elements, Ixy = -int xy dm; both about the
// origin of frame i-1, in the axes of frame i), then Im1, Im2, Im3 (theta[30..32]).
// pi1..pi16 as defined in the paper (reading-notes.md, "The 16 parameters").
void smart3_base_parameters(const Smart3Constants& k, const double theta[33], double pi[16]);

// Index helpers for theta.
enum Smart3StdIndex : int { kM = 0, kMx, kMy, kMz, kIxx, kIxy, kIxz, kIyy, kIyz, kIzz };
constexpr int smart3_theta_index(int link /*1..3*/, Smart3StdIndex p) { return 10 * (link - 1) + p; }
constexpr int smart3_theta_rotor_index(int joint /*1..3*/) { return 29 + joint; }

// The errata of the printed regressor as data. Entry (row, col) is 1-based. Expressions use
// ASCII: sig_i = sigma_i, sigd_i = sigma-dot_i, qd_i = q-dot_i, s2 = sin q2, c23 = cos(q2+q3),
// s23^2 = sin^2(q2+q3). The evidence starts with the classification in brackets.
struct Erratum {
  int row, col;
  const char* as_printed;
  const char* corrected;
  const char* evidence;
};
extern const Erratum smart3_errata[];
extern const int smart3_errata_count;

}  // namespace dynreg::paper
