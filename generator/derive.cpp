// Stage 3: derive. Kinematics, B, Christoffel C, g and the standard regressor, all exact.
#include "derive.hpp"

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

matrix cross(const matrix& a, const matrix& b) {
  return matrix(3, 1, GiNaC::lst{a(1, 0) * b(2, 0) - a(2, 0) * b(1, 0), a(2, 0) * b(0, 0) - a(0, 0) * b(2, 0),
                                 a(0, 0) * b(1, 0) - a(1, 0) * b(0, 0)});
}
ex dot(const matrix& a, const matrix& b) { return a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0) + a(2, 0) * b(2, 0); }
matrix sub(const matrix& a, const matrix& b) {
  return matrix(3, 1, GiNaC::lst{a(0, 0) - b(0, 0), a(1, 0) - b(1, 0), a(2, 0) - b(2, 0)});
}
// R^T a, canonical: a vector of frame 0 expressed in the axes of the frame R describes.
matrix in_frame(const Model& m, const matrix& R, const matrix& a) {
  matrix r(3, 1);
  for (int k = 0; k < 3; ++k) r(k, 0) = m.canon(R(0, k) * a(0, 0) + R(1, k) * a(1, 0) + R(2, k) * a(2, 0));
  return r;
}

// Linear velocity of a point fixed in link `link` (joints 1..link move it) per unit qd_j,
// and the link's angular velocity per unit qd_j, both in frame 0.
void point_jacobian(const Model& m, const matrix& point, int link, std::vector<matrix>& Jv,
                    std::vector<matrix>& Jw) {
  Jv.assign(m.n, matrix(3, 1));
  Jw.assign(m.n, matrix(3, 1));
  for (int j = 0; j < link; ++j) {
    if (m.desc.joints[j].type == JointType::revolute) {
      Jw[j] = m.axis_dir[j];
      Jv[j] = cross(m.axis_dir[j], sub(point, m.axis_point[j]));
    } else {
      Jv[j] = m.axis_dir[j];
    }
  }
}

}  // namespace

Kinematics derive_kinematics(const Model& m) {
  Kinematics k;
  const int n = m.n;
  for (int r = 0; r < 3; ++r) k.position(r, 0) = m.frames[n].p(r, 0);
  std::vector<matrix> Jv, Jw;
  point_jacobian(m, k.position, n, Jv, Jw);
  k.jacobian = matrix(3, n);
  k.geometric_jacobian = matrix(6, n);
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 3; ++r) {
      k.jacobian(r, j) = m.canon(Jv[j](r, 0));
      k.geometric_jacobian(r, j) = k.jacobian(r, j);
      k.geometric_jacobian(r + 3, j) = m.canon(Jw[j](r, 0));
    }
  for (int j = 0; j < n; ++j) k.v.emplace_back("v" + std::to_string(j + 1));
  for (int r = 0; r < 3; ++r) {
    ex Jv_r = 0;
    for (int j = 0; j < n; ++j) Jv_r += k.jacobian(r, j) * k.v[j];
    ex d = 0;
    for (int j = 0; j < n; ++j) d += m.dq(Jv_r, j) * m.qd[j];
    k.jacobian_dot_times(r, 0) = m.canon(d);
  }
  return k;
}

Dynamics derive_dynamics(const Model& m) {
  const int n = m.n, N = m.N();
  Dynamics dyn;
  dyn.B.assign(N, matrix(n, n));
  dyn.C.assign(N, matrix(n, n));
  dyn.g.assign(N, matrix(n, 1));
  std::vector<ex> U(N, ex(0));  // potential energy, per standard parameter

  matrix g0(3, 1, GiNaC::lst{m.desc.gravity[0], m.desc.gravity[1], m.desc.gravity[2]});
  for (int i = 1; i <= n; ++i) {
    if (m.desc.reference == InertialReference::previous_frame &&
        m.desc.joints[i - 1].type == JointType::prismatic)
      throw InputError(m.desc.joints[i - 1].pos,
                       "inertial_reference previous_frame needs joint " + std::to_string(i) +
                           " to be revolute: the origin of frame " + std::to_string(i - 1) +
                           " is not fixed in link " + std::to_string(i) + " (use own_frame)");
    const matrix& R = m.frames[i].R;
    matrix pref = reference_point(m, i);
    // The reference point must be fixed in link i (constant coordinates in frame i). With
    // previous_frame and modified DH, the origin of frame i-1 lies on joint i's axis only when
    // a_{i-1} = 0; otherwise it moves relative to link i as q_i changes.
    if (m.desc.reference == InertialReference::previous_frame) {
      matrix rel = in_frame(m, R, sub(pref, m.frames[i].p));
      for (int k = 0; k < 3; ++k)
        if (!m.is_constant(rel(k, 0)))
          throw InputError(m.desc.joints[i - 1].pos,
                           "inertial_reference previous_frame: the origin of frame " + std::to_string(i - 1) +
                               " is not fixed in link " + std::to_string(i) +
                               " (with modified DH it must lie on joint " + std::to_string(i) +
                               "'s axis, i.e. a = 0 on joint " + std::to_string(i) + "; use own_frame)");
    }
    std::vector<matrix> Jv0, Jw0, Jv(n), Jw(n);
    point_jacobian(m, pref, i, Jv0, Jw0);
    for (int j = 0; j < n; ++j) Jv[j] = in_frame(m, R, Jv0[j]), Jw[j] = in_frame(m, R, Jw0[j]);
    const int base = 10 * (i - 1);
    // T_i = 1/2 m v.v + v.(w x h) + 1/2 w^T I w, v and w in frame-i axes.
    for (int a = 0; a < i; ++a)
      for (int b = a; b < i; ++b) {
        const matrix &va = Jv[a], &vb = Jv[b], &wa = Jw[a], &wb = Jw[b];
        ex c[10];
        c[0] = dot(va, vb);
        matrix h = cross(va, wb).add(cross(vb, wa));  // v.(w x h) = h.(v x w)
        c[1] = h(0, 0), c[2] = h(1, 0), c[3] = h(2, 0);
        c[4] = wa(0, 0) * wb(0, 0);
        c[5] = wa(0, 0) * wb(1, 0) + wa(1, 0) * wb(0, 0);
        c[6] = wa(0, 0) * wb(2, 0) + wa(2, 0) * wb(0, 0);
        c[7] = wa(1, 0) * wb(1, 0);
        c[8] = wa(1, 0) * wb(2, 0) + wa(2, 0) * wb(1, 0);
        c[9] = wa(2, 0) * wb(2, 0);
        for (int p = 0; p < 10; ++p) {
          ex e = m.canon(c[p]);
          dyn.B[base + p](a, b) = e;
          dyn.B[base + p](b, a) = e;
        }
      }
    // U_i = -g0 . (m p_ref + R h)
    U[base + 0] = m.canon(-dot(g0, pref));
    matrix gi = in_frame(m, R, g0);
    for (int k = 0; k < 3; ++k) U[base + 1 + k] = -gi(k, 0);
  }
  // Rotor j+1 on link j spins about joint j+1's axis at k_r qd_{j+1} relative to link j: extra
  // kinetic energy 1/2 I_m [(a.w_j + k_r qd)^2 - (a.w_j)^2] (the paper's model, reading notes).
  for (int j = 0; j < n; ++j) {
    int r = m.rotor_index[j];
    if (r < 0) continue;
    ex kr = m.desc.joints[j].rotor->gear_ratio;
    dyn.B[r](j, j) = m.canon(kr * kr);
    for (int l = 0; l < j; ++l) {
      if (m.desc.joints[l].type != JointType::revolute) continue;
      ex e = m.canon(kr * dot(m.axis_dir[j], m.axis_dir[l]));
      dyn.B[r](j, l) = e;
      dyn.B[r](l, j) = e;
    }
  }

  dyn.Y_std = matrix(n, N);
  dyn.Y_std_id = matrix(n, N);
  for (int p = 0; p < N; ++p) {
    const matrix& Bp = dyn.B[p];
    for (int i = 0; i < n; ++i) dyn.g[p](i, 0) = m.canon(m.dq(U[p], i));
    // dB[k](i, j) = d B_ij / d q_k
    std::vector<matrix> dB(n, matrix(n, n));
    bool any = false;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) any = any || !Bp(i, j).is_zero();
    if (any)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i)
          for (int j = i; j < n; ++j) {
            ex d = m.canon(m.dq(Bp(i, j), k));
            dB[k](i, j) = d;
            dB[k](j, i) = d;
          }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        ex c = 0;
        if (any)
          for (int k = 0; k < n; ++k)
            c += (dB[k](i, j) + dB[j](i, k) - dB[i](j, k)) * m.qd[k];  // 2 x Christoffel
        dyn.C[p](i, j) = m.canon(c / 2);
      }
    for (int i = 0; i < n; ++i) {
      ex y = dyn.g[p](i, 0), yid = dyn.g[p](i, 0);
      for (int j = 0; j < n; ++j) {
        y += Bp(i, j) * m.sigmad[j] + dyn.C[p](i, j) * m.sigma[j];
        yid += Bp(i, j) * m.qdd[j] + dyn.C[p](i, j) * m.qd[j];
      }
      dyn.Y_std(i, p) = m.canon(y);
      dyn.Y_std_id(i, p) = m.canon(yid);
    }
  }
  // Friction at joint j: f_v * sigma_j (the reference velocity, as in the Slotine-Li adaptive
  // law; qd_j in the inverse-dynamics form) and f_c * sign(qd_j). Not part of B, C, g.
  for (int j = 0; j < n; ++j) {
    if (m.viscous_index[j] >= 0) {
      dyn.Y_std(j, m.viscous_index[j]) = m.sigma[j];
      dyn.Y_std_id(j, m.viscous_index[j]) = m.qd[j];
    }
    if (m.coulomb_index[j] >= 0) {
      dyn.Y_std(j, m.coulomb_index[j]) = m.sgn[j];
      dyn.Y_std_id(j, m.coulomb_index[j]) = m.sgn[j];
    }
  }
  return dyn;
}

}  // namespace dynreg::gen
