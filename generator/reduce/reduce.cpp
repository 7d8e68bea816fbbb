// Stage 4: reduce. Exact base parameters; verification of a declared set.
#include "reduce.hpp"
#include "exact_text.hpp"

#include "standard_parameters.hpp"

#include "reduce_modular.hpp"

#include <algorithm>
#include <optional>
#include <random>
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

// Exact arithmetic: rationals stay GiNaC numbers (no normal() needed); algebraic constants such
// as sqrt(3) from a DH angle are brought to normal form.
ex simplify(const ex& e) { return GiNaC::is_a<GiNaC::numeric>(e) ? e : e.normal(); }
bool zero(const ex& e) { return e.is_zero() || (!GiNaC::is_a<GiNaC::numeric>(e) && e.normal().is_zero()); }

// The regressor's columns, stacked over `samples` exact states: column j as (row, 1) -> value.
std::vector<SparseVec> sampled_columns(const Model& m, const Program& Y, int samples, ExactSampler& sampler,
                                       std::vector<SparseVec> cols) {
  const int n = m.n, N = m.N();
  cols.resize(N);
  int row0 = 0;
  for (const auto& c : cols)
    for (const auto& [k, val] : c) row0 = std::max(row0, k.first + 1);
  row0 = (row0 + n - 1) / n * n;
  for (int s = 0; s < samples; ++s) {
    std::vector<ex> y = evaluate_exactly(Y, sampler.next());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < N; ++j)
        if (!zero(y[i * N + j])) cols[j].emplace(Key{row0 + s * n + i, ex(1)}, y[i * N + j]);
  }
  return cols;
}

void axpy(SparseVec& v, const ex& a, const SparseVec& b) {  // v -= a b
  for (const auto& [k, c] : b) {
    auto it = v.find(k);
    if (it == v.end()) v.emplace(k, -a * c);
    else {
      it->second = simplify(it->second - a * c);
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
      for (size_t j = 0; j < r.size(); ++j) r[j] = simplify(r[j] - a * rows[b][j]);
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
    for (auto& x : r) x = simplify(x / s);
    for (auto& row : rows) {  // keep the basis reduced at the new pivot too
      ex a = row[pv];
      if (zero(a)) continue;
      for (size_t j = 0; j < row.size(); ++j) row[j] = simplify(row[j] - a * r[j]);
    }
    rows.push_back(r);
    pivot.push_back(pv);
    return true;
  }
};


// Forward elimination over the columns in `order`: the independent ones, and every dependent
// column as a combination of the independent ones before it.
struct Elimination {
  std::vector<int> ind;                  // independent columns
  std::vector<std::vector<ex>> beta;     // column j = sum_l beta[j][l] * column ind[l]
  std::vector<int> zero_columns;
};

Elimination eliminate(const std::vector<SparseVec>& cols, const std::vector<int>& order) {
  struct BasisVec {
    SparseVec v;
    Key pivot;
    std::vector<ex> T;  // v = sum_l T[l] * (independent column l)
  };
  std::vector<BasisVec> basis;
  Elimination el;
  el.beta.assign(cols.size(), std::vector<ex>());
  for (int j : order) {
    SparseVec v = cols[j];
    if (v.empty()) {
      el.zero_columns.push_back(j);
      continue;
    }
    std::vector<ex> alpha(basis.size());
    for (size_t b = 0; b < basis.size(); ++b) {
      auto it = v.find(basis[b].pivot);
      alpha[b] = it == v.end() ? ex(0) : it->second;
      if (!zero(alpha[b])) axpy(v, alpha[b], basis[b].v);
    }
    // column j = sum_b alpha_b basis_b + v
    std::vector<ex> comb(el.ind.size() + 1, ex(0));
    for (size_t b = 0; b < basis.size(); ++b)
      for (size_t l = 0; l < basis[b].T.size(); ++l) comb[l] += alpha[b] * basis[b].T[l];
    if (v.empty()) {
      comb.pop_back();
      for (auto& c : comb) c = simplify(c);
      el.beta[j] = comb;
      continue;
    }
    BasisVec nb;
    nb.pivot = v.begin()->first;
    ex s = v.begin()->second;
    for (auto& [k, c] : v) c = simplify(c / s);
    nb.v = v;
    nb.T.assign(el.ind.size() + 1, ex(0));
    for (size_t l = 0; l < el.ind.size(); ++l) nb.T[l] = simplify(-comb[l] / s);
    nb.T[el.ind.size()] = 1 / s;
    for (auto& bv : basis) bv.T.push_back(0);
    el.ind.push_back(j);
    basis.push_back(std::move(nb));
  }
  return el;
}

}  // namespace

namespace {

// Processing order decides which parameter of a group leads it (the earliest independent one).
// Link by link, with m, mz, Iyy last and rotors at the very end: these are the ones the classic
// regrouping rules (Khalil & Kleinfinger; Gautier) fold into the previous link or into Ixx, Izz,
// so the leads come out as the familiar XX, ZZ, MX, MY ... and rotor inertias join the link
// inertia about their axis (as the paper's k_r1^2 I_m1 in pi1).
std::vector<int> processing_order(const Model& m) {
  std::vector<int> order;
  static const int within[theta_layout::per_link] = {4, 5, 6, 8, 9, 1, 2, 7, 3, 0};  // Ixx Ixy Ixz Iyz Izz mx my Iyy mz m
  for (int i = 0; i < m.n; ++i)
    for (int k : within) order.push_back(theta_layout::link_offset(i) + k);
  for (int j = theta_layout::inertial_count(m.n); j < m.N(); ++j) order.push_back(j);
  return order;
}

// The exact column dependencies of Y_std: modular (every rational robot), or exact algebraic
// arithmetic on rational states for a robot constant that is not rational (sqrt(3)), with enough
// states for N columns, then two more at a time until the rank stops growing.
Elimination column_dependencies(const Model& m, const Program& regressor_std_id, const std::vector<int>& order,
                                BaseParameters& bp) {
  if (std::optional<ColumnDependencies> d = modular_dependencies(m, regressor_std_id, order)) {
    bp.samples = d->samples;
    return Elimination{d->independent, d->beta, d->zero_columns};
  }
  ExactSampler sampler(m);
  int samples = (m.N() + m.n - 1) / m.n + 2;
  std::vector<SparseVec> cols = sampled_columns(m, regressor_std_id, samples, sampler, {});
  Elimination el = eliminate(cols, order);
  for (;;) {
    cols = sampled_columns(m, regressor_std_id, 2, sampler, cols);
    samples += 2;
    Elimination more = eliminate(cols, order);
    const bool stable = more.ind == el.ind;
    el = std::move(more);
    if (stable) break;
  }
  bp.samples = samples;
  bp.decision = BaseParameters::Decision::rational;
  return el;
}

// P_a (p x N), pi_k = theta_ind[k] + sum_{dependent j} beta[j][k] theta_j, with the base
// parameters in the standard-parameter order of their leads (`ind` and `beta` reordered so).
matrix grouped_map(int N, std::vector<int>& ind, std::vector<std::vector<ex>>& beta) {
  const int p = static_cast<int>(ind.size());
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
  matrix Pa(p, N);
  for (int k = 0; k < p; ++k) Pa(k, ind[k]) = 1;
  for (int j = 0; j < N; ++j)
    for (size_t k = 0; k < beta[j].size(); ++k) Pa(k, j) = beta[j][k];
  return Pa;
}

// The robot file's declared set as a matrix Pd (d x N): each one linear in theta, no constant
// term, not zero.
matrix declared_matrix(const Model& m) {
  const int N = m.N();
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
      throw InputError(decl[d].pos, "base parameter '" + decl[d].name + "' has a constant term '" + exact::text(rest.expand()) + "'");
    if (e.is_zero()) throw InputError(decl[d].pos, "base parameter '" + decl[d].name + "' is zero");
  }
  return Pd;
}

// M (d x p), Pd = M P_a: each declared parameter in the span of the identifiable groups (rows of
// P_a), none a combination of those before it, and together a base (d = p).
matrix declared_in_groups(const Model& m, const matrix& Pd, const matrix& Pa, const std::vector<int>& ind) {
  const int N = m.N(), p = static_cast<int>(ind.size());
  const auto& decl = m.desc.declared_base;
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
                                          exact::text((Pd(d, j) - r).normal()) + "*" + m.theta_names[j] + " (it has " +
                                          exact::text(Pd(d, j)) + "*" + m.theta_names[j] + ")");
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
  return M;
}

// pi = P theta: names and values of the rows of P.
void set_map(const Model& m, const matrix& P, const std::vector<std::string>& names, BaseParameters& bp) {
  bp.P = P;
  for (size_t k = 0; k < names.size(); ++k) {
    bp.names.push_back(names[k]);
    ex v = 0;
    for (int j = 0; j < m.N(); ++j) v += P(k, j) * m.theta[j];
    bp.values.push_back(v);
  }
}

}  // namespace

BaseParameters reduce_base_parameters(const Model& m, const Program& regressor_std_id) {
  BaseParameters bp;
  Elimination el = column_dependencies(m, regressor_std_id, processing_order(m), bp);
  bp.unidentifiable = el.zero_columns;
  std::vector<int> ind = el.ind;
  const matrix Pa = grouped_map(m.N(), ind, el.beta);
  const int p = static_cast<int>(ind.size());
  bp.lead = ind;
  if (m.desc.declared_base.empty()) {
    std::vector<std::string> names;
    for (int k = 0; k < p; ++k) names.push_back("pi" + std::to_string(k + 1));
    set_map(m, Pa, names, bp);
    bp.Minv = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(p));
    return bp;
  }
  bp.declared = true;
  const matrix Pd = declared_matrix(m);
  bp.Minv = declared_in_groups(m, Pd, Pa, ind).inverse();
  std::vector<std::string> names;
  for (const auto& d : m.desc.declared_base) names.push_back(d.name);
  set_map(m, Pd, names, bp);
  return bp;
}

}  // namespace dynreg::gen
