// Stage 3: the task-space functions of a non-redundant arm (the paper's section 2, eqs. (4)-(6)):
//   B_x rd + C_x r + g_x = Y_x pi,   Y_x = J^-T Y(q, qd, sigma, sigmad),
//   sigma = J^-1 r,   sigmad = J^-1 (rd - Jdot sigma),
// which is B_x = J^-T B J^-1, C_x = J^-T (C - B J^-1 Jdot) J^-1, g_x = J^-T g substituted into
// B sigmad + C sigma + g. For m = 6 J is the geometric Jacobian and Jdot sigma the derivative
// of its columns (the linear rows of the point x, the angular rows z_j turning with the link
// that carries joint j).
//
// J^-1 = adj(J) / det J, in straight-line code without branches or pivots: the adjugate by
// Laplace expansion with every minor shared. T(S) is the minor of the first k rows and the
// columns S (k = |S|), U(S) that of the last k rows, each a named step computed from the
// minors one size smaller; cofactor (i, j) is the generalized Laplace expansion along the first
// i rows of J without row i and column j, the sum over S of +-T(S) U(complement of S). For m = 3
// these are the familiar cofactors of two products each. For m = 6 it is general: nothing is
// assumed about the wrist (a spherical wrist would make J block-triangular at the wrist centre
// and cheaper to invert, but needs the point moved there and a detection of the structure; the
// general form costs a few hundred operations next to the thousands of Y_x itself, see the op
// counts in the generated header). J^-T Y is then the explicit J^-1 (m^2 products, shared by
// sigma, sigmad and Y_x) applied to every column of Y: m products per entry, which in straight
// line code is cheaper than any column-wise solve.
#include "derive.hpp"
#include "derive_kinematics.hpp"

#include <fmt/format.h>

#include <bitset>
#include <map>

namespace dynreg::gen {

using GiNaC::ex;

namespace {

using Matrix = std::vector<std::vector<ex>>;  // [row][column]

int popcount(unsigned s) { return static_cast<int>(std::bitset<32>(s).count()); }

std::vector<int> members(unsigned s, int m) {
  std::vector<int> c;
  for (int j = 0; j < m; ++j)
    if (s & (1u << j)) c.push_back(j);
  return c;
}

std::string set_name(unsigned s, int m) {
  std::string nm;
  for (int j : members(s, m)) nm += std::to_string(j + 1);
  return nm;
}

// The minors of J by rows from the top (T) and from the bottom (U), each computed once.
class Minors {
 public:
  Minors(const Matrix& J, ProgramBuilder& P) : J_(J), P_(P), m_(static_cast<int>(J.size())) {}

  // det of rows 0..k-1 and the columns `s`, by expansion along its last row.
  ex top(unsigned s) { return minor(s, top_, "T", [&](int k) { return k - 1; }, true); }
  // det of rows m-k..m-1 and the columns `s`, by expansion along its first row.
  ex bottom(unsigned s) { return minor(s, bottom_, "U", [&](int k) { return m_ - k; }, false); }

  // (-1)^(i+j) det of J without row i and column j: Laplace along the first i rows.
  ex cofactor(int i, int j) {
    const unsigned rest = ((1u << m_) - 1) & ~(1u << j);
    ex sum = 0;
    for (unsigned s = rest;; s = (s - 1) & rest) {
      if (popcount(s) == i) {
        int pos = 0, k = 0;  // positions of s's columns within `rest`
        for (int c : members(rest, m_)) {
          if (s & (1u << c)) pos += k;
          ++k;
        }
        const bool neg = ((pos + i * (i - 1) / 2 + i + j) & 1) != 0;
        ex term = top(s) * bottom(rest & ~s);
        sum += neg ? -term : term;
      }
      if (s == 0) break;
    }
    return sum;
  }

 private:
  template <class Row>
  ex minor(unsigned s, std::map<unsigned, ex>& memo, const char* tag, Row row_of, bool last_row) {
    const int k = popcount(s);
    if (k == 0) return 1;
    auto it = memo.find(s);
    if (it != memo.end()) return it->second;
    const int row = row_of(k);
    const std::vector<int> cols = members(s, m_);
    ex sum = 0;
    for (int c = 0; c < k; ++c) {
      const bool neg = (((last_row ? k - 1 : 0) + c) & 1) != 0;
      ex term = J_[row][cols[c]] * (last_row ? top(s & ~(1u << cols[c])) : bottom(s & ~(1u << cols[c])));
      sum += neg ? -term : term;
    }
    ex v = k == 1 ? sum : P_.let(sum, tag + set_name(s, m_));
    memo[s] = v;
    return v;
  }

  const Matrix& J_;
  ProgramBuilder& P_;
  int m_;
  std::map<unsigned, ex> top_, bottom_;
};

// What every task program starts with: the chain, J (m x n), its adjugate and determinant.
struct TaskJacobian {
  Chain chain;
  Matrix J, adj;  // adj[j][i] = cofactor (i, j)
  ex det;
};

TaskJacobian task_jacobian(const Model& m, int rows, ProgramBuilder& P) {
  TaskJacobian t;
  t.chain = compose(m, P);
  const int n = m.n;
  P.block(rows == 3 ? "task Jacobian J: linear velocity of x" : "task Jacobian J: linear velocity of x, angular velocity of link n");
  t.J.assign(rows, std::vector<ex>(n));
  for (int j = 0; j < n; ++j) {
    const V3 lin = jacobian_linear_column(m, t.chain, j, t.chain.x), ang = jacobian_angular_column(m, t.chain, j);
    for (int r = 0; r < rows; ++r) t.J[r][j] = P.let(r < 3 ? lin[r] : ang[r - 3], fmt::format("J{}_{}", r + 1, j + 1));
  }
  P.block("minors of J (T: first rows, U: last rows), shared by the cofactors");
  Minors minors(t.J, P);
  Matrix cof(rows, std::vector<ex>(n));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < n; ++j) cof[i][j] = minors.cofactor(i, j);
  P.block("adjugate adj(J) and determinant det J");
  t.adj.assign(n, std::vector<ex>(rows));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < rows; ++i) t.adj[j][i] = P.let(cof[i][j], fmt::format("adj{}_{}", j + 1, i + 1));
  ex det = 0;
  for (int j = 0; j < n; ++j) det += t.J[0][j] * t.adj[j][0];
  t.det = P.keep(det, "det");
  return t;
}

ProgramBuilder builder(const Model& m) {
  return ProgramBuilder([&m](const ex& e) { return m.canon(e); });
}

// J, adj(J) and det J derived once, as a shared part both task programs include: the emitter
// prints it once, as the helper task_jacobian that fills the struct tj.
struct SharedTaskJacobian {
  SharedPart part;
  TaskJacobian t;  // in the part's symbols
};

SharedTaskJacobian shared_task_jacobian(const Model& m, int rows) {
  ProgramBuilder P = builder(m);
  SharedTaskJacobian s;
  s.t = task_jacobian(m, rows, P);
  s.part = SharedPart{"task_jacobian", "tj", "the task Jacobian J, its adjugate adj(J) and det J", P.take()};
  return s;
}

// A structurally rank-deficient J has det J = 0 at every state: exact values at a few random
// states tell (a polynomial that is not identically zero vanishes at a random rational point
// with negligible probability, and three agree).
bool identically_singular(const Model& m, const SharedTaskJacobian& tj) {
  Program prog = tj.part.program;
  prog.outputs.push_back(Output{"det", tj.t.det, ""});
  ExactSampler sampler(m);
  for (int k = 0; k < 3; ++k)
    if (!evaluate_exactly(prog, sampler.next())[0].is_zero()) return false;
  return true;
}

Program velocity_program(const Model& m, const ExtraInputs& in, const SharedTaskJacobian& tj) {
  ProgramBuilder P = builder(m);
  P.include(tj.part);
  const TaskJacobian& t = tj.t;
  const int rows = static_cast<int>(t.J.size());
  P.block("sigma = adj(J) r / det J");
  for (int j = 0; j < m.n; ++j) {
    ex s = 0;
    for (int i = 0; i < rows; ++i) s += t.adj[j][i] * in.r[i];
    P.output(fmt::format("sigma[{}]", j), in.inv_det * s, fmt::format("joint {}", j + 1));
  }
  return P.take();
}

Program regressor_program(const Model& m, const ExtraInputs& in, const SharedTaskJacobian& tj) {
  ProgramBuilder P = builder(m);
  P.include(tj.part);
  const TaskJacobian& t = tj.t;
  const int n = m.n, N = m.N(), rows = static_cast<int>(t.J.size());
  P.block("J^-1 = adj(J) / det J");
  Matrix Jinv(n, std::vector<ex>(rows));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < rows; ++i) Jinv[j][i] = P.let(in.inv_det * t.adj[j][i], fmt::format("Jinv{}_{}", j + 1, i + 1));
  P.block("sigma = J^-1 r");
  std::vector<ex> sigma(n), sigmad(n);
  for (int j = 0; j < n; ++j) {
    ex s = 0;
    for (int i = 0; i < rows; ++i) s += Jinv[j][i] * in.r[i];
    sigma[j] = P.let(s, fmt::format("sigma{}", j + 1));
  }
  const JacobianDot d = jacobian_dot_columns(m, t.chain, P);
  P.block("Jdot sigma, then sigmad = J^-1 (rd - Jdot sigma)");
  std::vector<ex> jds(rows);
  for (int r = 0; r < rows; ++r) {
    ex s = 0;
    for (int j = 0; j < n; ++j) s += sigma[j] * (r < 3 ? d.linear[j][r] : d.angular[j][r - 3]);
    jds[r] = P.let(s, fmt::format("Jds{}", r + 1));
  }
  for (int j = 0; j < n; ++j) {
    ex s = 0;
    for (int i = 0; i < rows; ++i) s += Jinv[j][i] * (in.rd[i] - jds[i]);
    sigmad[j] = P.let(s, fmt::format("sigmad{}", j + 1));
  }
  Rates rates = slotine_li_rates(m);
  rates.w = sigma;
  rates.ud = sigmad;
  const std::vector<std::vector<ex>> Y = regressor_columns(m, P, rates);
  P.block("Y(q, qd, sigma, sigmad), one entry per row and standard parameter");
  std::vector<std::vector<ex>> y(N, std::vector<ex>(n));
  for (int col = 0; col < N; ++col)
    for (int k = 0; k < n; ++k) y[col][k] = P.let(Y[col][k], fmt::format("Y{}_{}", k + 1, col));
  const std::vector<int> block = column_blocks(m, P);
  for (int i = 0; i < rows; ++i)
    for (int col = 0; col < N; ++col) {
      ex e = 0;
      for (int k = 0; k < n; ++k) e += Jinv[k][i] * y[col][k];
      P.output(fmt::format("Yx[{}]", i * N + col), e, fmt::format("row {}, {}", i + 1, m.theta_names[col]), block[col]);
    }
  return P.take();
}

}  // namespace

void derive_task(const Model& m, const ExtraInputs& in, DerivedPrograms& out) {
  TaskShape& t = out.task;
  if (m.n != 3 && m.n != 6) {
    t.absent = fmt::format("n = {}: the task Jacobian is square only for n = 3 (position task, m = 3) or n = 6 "
                           "(position and orientation, m = 6)", m.n);
    return;
  }
  const SharedTaskJacobian tj = shared_task_jacobian(m, m.n);
  if (identically_singular(m, tj)) {
    t.absent = fmt::format("det J = 0 at every configuration: the {} x {} task Jacobian is rank-deficient by its structure",
                           m.n, m.n);
    return;
  }
  t.m = m.n;
  out.parts.push_back(tj.part);
  out.programs["task_regressor"] = regressor_program(m, in, tj);
  out.programs["task_velocity"] = velocity_program(m, in, tj);
}

}  // namespace dynreg::gen
