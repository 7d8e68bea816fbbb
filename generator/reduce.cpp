// Stage 4: reduce. Exact base parameters; verification of a declared set.
#include "reduce.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// A regressor column as a sparse vector: (row, monomial) -> constant coefficient.
using Key = std::pair<int, ex>;
struct KeyLess {
  bool operator()(const Key& a, const Key& b) const {
    if (a.first != b.first) return a.first < b.first;
    return a.second.compare(b.second) < 0;
  }
};
using SparseVec = std::map<Key, ex, KeyLess>;

bool zero(const ex& e) { return e.is_zero() || e.normal().is_zero(); }

SparseVec to_sparse(const Model& m, const matrix& Y, int col) {
  SparseVec v;
  GiNaC::lst vars = m.variables();
  auto has_var = [&](const ex& f) {
    for (const auto& x : vars)
      if (f.has(x)) return true;
    return false;
  };
  for (unsigned i = 0; i < Y.rows(); ++i) {
    ex e = Y(i, col);
    if (e.is_zero()) continue;
    auto add_term = [&](const ex& t) {
      ex coeff = 1, mono = 1;
      if (GiNaC::is_a<GiNaC::mul>(t)) {
        for (size_t k = 0; k < t.nops(); ++k) (has_var(t.op(k)) ? mono : coeff) *= t.op(k);
      } else {
        (has_var(t) ? mono : coeff) = t;
      }
      Key key{static_cast<int>(i), mono};
      auto it = v.find(key);
      if (it == v.end()) v.emplace(key, coeff);
      else it->second += coeff;
    };
    if (GiNaC::is_a<GiNaC::add>(e))
      for (size_t k = 0; k < e.nops(); ++k) add_term(e.op(k));
    else
      add_term(e);
  }
  for (auto it = v.begin(); it != v.end();) it = zero(it->second) ? v.erase(it) : std::next(it);
  return v;
}

void axpy(SparseVec& v, const ex& a, const SparseVec& b) {  // v -= a b
  for (const auto& [k, c] : b) {
    auto it = v.find(k);
    if (it == v.end()) v.emplace(k, -a * c);
    else {
      it->second = (it->second - a * c).normal();
      if (zero(it->second)) v.erase(it);
    }
  }
}

// Exact elimination over a sequence of dense rational rows (for declared sets).
struct RowSpace {
  std::vector<std::vector<ex>> rows;  // reduced, each with pivot 1
  std::vector<int> pivot;
  // Reduces r against the basis; returns true if r is in the span (r becomes the residual).
  bool reduce(std::vector<ex>& r) const {
    for (size_t b = 0; b < rows.size(); ++b) {
      ex a = r[pivot[b]];
      if (zero(a)) continue;
      for (size_t j = 0; j < r.size(); ++j) r[j] = (r[j] - a * rows[b][j]).normal();
    }
    for (const auto& x : r)
      if (!zero(x)) return false;
    return true;
  }
  bool add(std::vector<ex> r) {
    if (reduce(r)) return false;
    int pv = 0;
    while (zero(r[pv])) ++pv;
    ex s = r[pv];
    for (auto& x : r) x = (x / s).normal();
    for (auto& row : rows) {  // keep the basis reduced at the new pivot too
      ex a = row[pv];
      if (zero(a)) continue;
      for (size_t j = 0; j < row.size(); ++j) row[j] = (row[j] - a * r[j]).normal();
    }
    rows.push_back(r);
    pivot.push_back(pv);
    return true;
  }
};

matrix combine(const std::vector<matrix>& cols, const std::vector<int>& idx, const matrix& Minv, int d,
               const Model& m) {
  matrix r(cols[0].rows(), cols[0].cols());
  for (size_t k = 0; k < idx.size(); ++k) {
    ex w = Minv(k, d);
    if (w.is_zero()) continue;
    r = r.add(cols[idx[k]].mul_scalar(w));
  }
  for (unsigned i = 0; i < r.rows(); ++i)
    for (unsigned j = 0; j < r.cols(); ++j) r(i, j) = m.canon(r(i, j));
  return r;
}

std::string ex_str(const ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

}  // namespace

BaseParameters reduce_base_parameters(const Model& m, const Dynamics& dyn) {
  const int N = m.N(), n = m.n;
  // --- automatic: forward elimination over the columns of Y_std in parameter order ---
  struct BasisVec {
    SparseVec v;
    Key pivot;
    std::vector<ex> T;  // v = sum_l T[l] * (independent column l)
  };
  std::vector<BasisVec> basis;
  std::vector<int> ind;                                   // independent columns
  std::vector<std::vector<ex>> beta(N, std::vector<ex>());  // column j = sum_l beta[j][l] * column ind[l]
  BaseParameters bp;
  // Processing order decides which parameter of a group leads it (the earliest independent one).
  // Link by link, with m, mz, Iyy last and rotors at the very end: these are the ones the
  // classic regrouping rules (Khalil & Kleinfinger; Gautier) fold into the previous link or into
  // Ixx, Izz, so the leads come out as the familiar XX, ZZ, MX, MY ... and rotor inertias join
  // the link inertia about their axis (as the paper's k_r1^2 I_m1 in pi1).
  std::vector<int> order;
  static const int within[10] = {4, 5, 6, 8, 9, 1, 2, 7, 3, 0};  // Ixx Ixy Ixz Iyz Izz mx my Iyy mz m
  for (int i = 0; i < n; ++i)
    for (int k : within) order.push_back(10 * i + k);
  for (int j = 10 * n; j < N; ++j) order.push_back(j);
  for (int j : order) {
    SparseVec v = to_sparse(m, dyn.Y_std, j);
    if (v.empty()) {
      bp.unidentifiable.push_back(j);
      continue;
    }
    std::vector<ex> alpha(basis.size());
    for (size_t b = 0; b < basis.size(); ++b) {
      auto it = v.find(basis[b].pivot);
      alpha[b] = it == v.end() ? ex(0) : it->second;
      if (!zero(alpha[b])) axpy(v, alpha[b], basis[b].v);
    }
    // column j = sum_b alpha_b basis_b + v
    std::vector<ex> comb(ind.size() + 1, ex(0));
    for (size_t b = 0; b < basis.size(); ++b)
      for (size_t l = 0; l < basis[b].T.size(); ++l) comb[l] += alpha[b] * basis[b].T[l];
    if (v.empty()) {
      comb.pop_back();
      for (auto& c : comb) c = c.normal();
      beta[j] = comb;
      continue;
    }
    BasisVec nb;
    nb.pivot = v.begin()->first;
    ex s = v.begin()->second;
    for (auto& [k, c] : v) c = (c / s).normal();
    nb.v = v;
    nb.T.assign(ind.size() + 1, ex(0));
    for (size_t l = 0; l < ind.size(); ++l) nb.T[l] = (-comb[l] / s).normal();
    nb.T[ind.size()] = 1 / s;
    for (auto& b : basis) b.T.push_back(0);
    ind.push_back(j);
    basis.push_back(std::move(nb));
  }
  const int p = static_cast<int>(ind.size());
  // P_a: pi_k = theta_ind[k] + sum_{dependent j} beta[j][k] theta_j
  // Base parameters in standard-parameter order of their leads.
  {
    std::vector<int> perm(p);
    for (int k = 0; k < p; ++k) perm[k] = k;
    std::sort(perm.begin(), perm.end(), [&](int a, int b) { return ind[a] < ind[b]; });
    std::vector<int> ind2(p);
    for (int k = 0; k < p; ++k) ind2[k] = ind[perm[k]];
    for (auto& bj : beta)
      if (!bj.empty()) {
        bj.resize(p, ex(0));  // columns found later do not enter earlier combinations
        std::vector<ex> b2(p);
        for (int k = 0; k < p; ++k) b2[k] = bj[perm[k]];
        bj = b2;
      }
    ind = ind2;
  }
  matrix Pa(p, N);
  for (int k = 0; k < p; ++k) Pa(k, ind[k]) = 1;
  for (int j = 0; j < N; ++j)
    for (size_t k = 0; k < beta[j].size(); ++k) Pa(k, j) = beta[j][k];

  matrix Minv = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(p));
  if (m.desc.declared_base.empty()) {
    bp.P = Pa;
    for (int k = 0; k < p; ++k) {
      bp.names.push_back("pi" + std::to_string(k + 1));
      ex v = 0;
      for (int j = 0; j < N; ++j) v += Pa(k, j) * m.theta[j];
      bp.values.push_back(v);
    }
  } else {
    bp.declared = true;
    std::map<std::string, ex> names;
    for (const auto& [nm, v] : m.desc.constants) names[nm] = v;
    for (int j = 0; j < N; ++j) names[m.theta_names[j]] = m.theta[j];
    const auto& decl = m.desc.declared_base;
    matrix Pd(decl.size(), N);
    for (size_t d = 0; d < decl.size(); ++d) {
      ex e = parse_expression(decl[d].text, names, decl[d].pos).expand();
      ex rest = e;
      for (int j = 0; j < N; ++j) {
        ex c = e.coeff(m.theta[j], 1);
        for (int l = 0; l < N; ++l)
          if (c.has(m.theta[l]))
            throw InputError(decl[d].pos, "base parameter '" + decl[d].name + "' is not linear in the standard parameters");
        Pd(d, j) = c;
        rest -= c * m.theta[j];
      }
      if (!zero(rest.expand()))
        throw InputError(decl[d].pos, "base parameter '" + decl[d].name + "' has a constant term '" + ex_str(rest.expand()) + "'");
      if (e.is_zero()) throw InputError(decl[d].pos, "base parameter '" + decl[d].name + "' is zero");
    }
    // Each declared parameter must lie in the span of the identifiable groups (rows of P_a).
    matrix M(decl.size(), p);
    for (size_t d = 0; d < decl.size(); ++d) {
      for (int k = 0; k < p; ++k) M(d, k) = Pd(d, ind[k]);
      for (int j = 0; j < N; ++j) {
        ex r = Pd(d, j);
        for (int k = 0; k < p; ++k) r -= M(d, k) * Pa(k, j);
        if (!zero(r))
          throw InputError(decl[d].pos, "base parameter '" + decl[d].name +
                                            "' is not identifiable: standard parameters enter the dynamics only in fixed "
                                            "combinations, and with the terms it has it would also need " +
                                            ex_str((Pd(d, j) - r).normal()) + "*" + m.theta_names[j] + " (it has " +
                                            ex_str(Pd(d, j)) + "*" + m.theta_names[j] + ")");
      }
    }
    RowSpace rs;
    for (size_t d = 0; d < decl.size(); ++d) {
      std::vector<ex> row(p);
      for (int k = 0; k < p; ++k) row[k] = M(d, k);
      if (!rs.add(row))
        throw InputError(decl[d].pos, "base parameter '" + decl[d].name +
                                          "' is redundant: it is a combination of the declared ones before it (the dynamics have " +
                                          std::to_string(p) + " base parameters)");
    }
    if (static_cast<int>(decl.size()) < p) {
      for (int k = 0; k < p; ++k) {
        std::vector<ex> e(p, ex(0));
        e[k] = 1;
        if (!rs.reduce(e))
          throw InputError(m.desc.declared_base_pos,
                           "the declared base parameters are not a base: standard parameter '" + m.theta_names[ind[k]] +
                               "' cannot be expressed by them (" + std::to_string(decl.size()) + " declared, the dynamics have " +
                               std::to_string(p) + ")");
      }
    }
    Minv = M.inverse();
    bp.P = Pd;
    for (size_t d = 0; d < decl.size(); ++d) {
      bp.names.push_back(decl[d].name);
      ex v = 0;
      for (int j = 0; j < N; ++j) v += Pd(d, j) * m.theta[j];
      bp.values.push_back(v);
    }
  }
  bp.lead = ind;
  bp.Minv = Minv;
  // Y = Y_a M^-1 (M = 1 for the automatic set), likewise B, C, g.
  std::vector<matrix> Ycols(N), Yidcols(N);
  for (int j = 0; j < N; ++j) {
    Ycols[j] = matrix(n, 1);
    Yidcols[j] = matrix(n, 1);
    for (int i = 0; i < n; ++i) Ycols[j](i, 0) = dyn.Y_std(i, j), Yidcols[j](i, 0) = dyn.Y_std_id(i, j);
  }
  bp.Y = matrix(n, p);
  bp.Y_id = matrix(n, p);
  for (int d = 0; d < p; ++d) {
    matrix y = combine(Ycols, ind, Minv, d, m), yid = combine(Yidcols, ind, Minv, d, m);
    for (int i = 0; i < n; ++i) bp.Y(i, d) = y(i, 0), bp.Y_id(i, d) = yid(i, 0);
    bp.B.push_back(combine(dyn.B, ind, Minv, d, m));
    bp.C.push_back(combine(dyn.C, ind, Minv, d, m));
    bp.g.push_back(combine(dyn.g, ind, Minv, d, m));
  }
  return bp;
}

}  // namespace dynreg::gen
