// Stage 4: base-parameter decision in modular arithmetic (see reduce_modular.hpp).
#include "reduce_modular.hpp"

#include <map>
#include <random>
#include <stdexcept>
#include <string>

namespace dynreg::gen {

using GiNaC::ex;
using u64 = unsigned long long;
using u128 = unsigned __int128;
using i128 = __int128;

namespace {

constexpr u64 kPrimes[3] = {4611686018427387847ull, 4611686018427387817ull, 2305843009213693951ull};

struct Field {
  u64 p;
  u64 add(u64 a, u64 b) const { u64 r = a + b; return r >= p ? r - p : r; }
  u64 sub(u64 a, u64 b) const { return a >= b ? a - b : a + p - b; }
  u64 mul(u64 a, u64 b) const { return static_cast<u64>(static_cast<u128>(a) * b % p); }
  u64 pow(u64 a, u64 e) const {
    u64 r = 1;
    for (; e; e >>= 1, a = mul(a, a))
      if (e & 1) r = mul(r, a);
    return r;
  }
  u64 inv(u64 a) const { return pow(a, p - 2); }
  // A rational number mod p; false when its denominator is a multiple of p.
  bool of(const GiNaC::numeric& x, u64& out) const {
    const GiNaC::numeric P(static_cast<long>(p));
    const u64 num = static_cast<u64>(GiNaC::mod(x.numer(), P).to_long());
    const u64 den = static_cast<u64>(GiNaC::mod(x.denom(), P).to_long());
    if (den == 0) return false;
    out = mul(num, inv(den));
    return true;
  }
};

// A program compiled to sums of monomials over variable indices: inputs first, then steps.
struct Monomial {
  GiNaC::numeric coeff;
  std::vector<std::pair<int, int>> factors;  // (variable, exponent)
};
struct Compiled {
  std::vector<std::vector<Monomial>> steps, outputs;
  int inputs = 0;
};

bool compile_poly(const ex& e0, const std::map<ex, int, GiNaC::ex_is_less>& index, std::vector<Monomial>& out) {
  ex e = e0.expand();
  if (e.is_zero()) return true;
  auto term = [&](const ex& t) {
    Monomial mono{GiNaC::numeric(1), {}};
    auto factor = [&](const ex& f) {
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        if (!GiNaC::ex_to<GiNaC::numeric>(f).is_rational()) return false;
        mono.coeff *= GiNaC::ex_to<GiNaC::numeric>(f);
        return true;
      }
      ex base = f;
      int k = 1;
      if (GiNaC::is_a<GiNaC::power>(f)) {
        if (!GiNaC::is_a<GiNaC::numeric>(f.op(1)) || !GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer()) return false;
        base = f.op(0);
        k = GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int();
      }
      auto it = index.find(base);
      if (it == index.end()) return false;
      mono.factors.emplace_back(it->second, k);
      return true;
    };
    bool ok = true;
    if (GiNaC::is_a<GiNaC::mul>(t))
      for (size_t k = 0; k < t.nops(); ++k) ok = ok && factor(t.op(k));
    else
      ok = factor(t);
    out.push_back(mono);
    return ok;
  };
  if (GiNaC::is_a<GiNaC::add>(e)) {
    for (size_t k = 0; k < e.nops(); ++k)
      if (!term(e.op(k))) return false;
    return true;
  }
  return term(e);
}

std::optional<Compiled> compile(const Model& m, const Program& p) {
  std::map<ex, int, GiNaC::ex_is_less> index;
  for (int j = 0; j < m.n; ++j)
    for (const ex& v : {ex(m.s[j]), ex(m.c[j]), ex(m.q[j]), ex(m.qd[j]), ex(m.qdd[j]), ex(m.sgn[j])})
      index.emplace(v, static_cast<int>(index.size()));
  Compiled c;
  c.inputs = static_cast<int>(index.size());
  for (const auto& st : p.steps) {
    c.steps.emplace_back();
    if (!compile_poly(st.value, index, c.steps.back())) return std::nullopt;
    index.emplace(st.symbol, static_cast<int>(index.size()));
  }
  for (const auto& o : p.outputs) {
    c.outputs.emplace_back();
    if (!compile_poly(o.value, index, c.outputs.back())) return std::nullopt;
  }
  return c;
}

// The compiled program over F_p, with its rational coefficients reduced once.
class ModularProgram {
 public:
  ModularProgram(const Compiled& c, const Field& F) : c_(c), F_(F) {
    auto reduce = [&](const std::vector<std::vector<Monomial>>& polys, std::vector<std::vector<u64>>& out) {
      for (const auto& poly : polys) {
        out.emplace_back();
        for (const auto& mono : poly) {
          u64 v = 0;
          if (!F.of(mono.coeff, v)) throw std::domain_error("coefficient not invertible mod p");
          out.back().push_back(v);
        }
      }
    };
    reduce(c.steps, step_coeff_);
    reduce(c.outputs, out_coeff_);
  }
  std::vector<u64> outputs(std::vector<u64> v) const {
    for (size_t s = 0; s < c_.steps.size(); ++s) v.push_back(eval(c_.steps[s], step_coeff_[s], v));
    std::vector<u64> out;
    for (size_t o = 0; o < c_.outputs.size(); ++o) out.push_back(eval(c_.outputs[o], out_coeff_[o], v));
    return out;
  }

 private:
  u64 eval(const std::vector<Monomial>& poly, const std::vector<u64>& coeff, const std::vector<u64>& v) const {
    u64 r = 0;
    for (size_t k = 0; k < poly.size(); ++k) {
      u64 t = coeff[k];
      for (const auto& [var, e] : poly[k].factors)
        for (int i = 0; i < e; ++i) t = F_.mul(t, v[var]);
      r = F_.add(r, t);
    }
    return r;
  }
  const Compiled& c_;
  const Field& F_;
  std::vector<std::vector<u64>> step_coeff_, out_coeff_;
};

// Random inputs over F_p, in the order of compile(): s, c, q, qd, qdd, sgn per joint.
std::vector<u64> random_inputs(const Model& m, const Field& F, std::mt19937_64& rng) {
  std::vector<u64> v;
  for (int j = 0; j < m.n; ++j) {
    u64 t, d;
    do {
      t = rng() % F.p;
      d = F.add(1, F.mul(t, t));
    } while (d == 0);
    const u64 di = F.inv(d);
    v.push_back(F.mul(F.add(t, t), di));
    v.push_back(F.mul(F.sub(1, F.mul(t, t)), di));
    for (int k = 0; k < 4; ++k) v.push_back(rng() % F.p);
  }
  return v;
}

// Stacked columns: cols[j][row].
using Columns = std::vector<std::vector<u64>>;
void add_samples(const Model& m, const ModularProgram& P, const Field& F, std::mt19937_64& rng, int samples, Columns& cols) {
  const int n = m.n, N = m.N();
  cols.resize(N);
  for (int s = 0; s < samples; ++s) {
    std::vector<u64> y = P.outputs(random_inputs(m, F, rng));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < N; ++j) cols[j].push_back(y[i * N + j]);
  }
}

struct ModElimination {
  std::vector<int> ind;
  std::vector<std::vector<u64>> beta;  // per column, over ind (mod p)
  std::vector<int> zero_columns;
};

ModElimination eliminate(const Columns& cols, const std::vector<int>& order, const Field& F) {
  struct Basis {
    std::vector<u64> v;
    size_t pivot;
    std::vector<u64> T;  // v = sum_l T[l] column ind[l]
  };
  std::vector<Basis> basis;
  ModElimination el;
  el.beta.assign(cols.size(), {});
  for (int j : order) {
    std::vector<u64> v = cols[j];
    std::vector<u64> comb(el.ind.size(), 0);
    for (const auto& b : basis) {
      const u64 a = v[b.pivot];
      if (!a) continue;
      for (size_t r = 0; r < v.size(); ++r) v[r] = F.sub(v[r], F.mul(a, b.v[r]));
      for (size_t l = 0; l < b.T.size(); ++l) comb[l] = F.add(comb[l], F.mul(a, b.T[l]));
    }
    size_t pv = 0;
    while (pv < v.size() && v[pv] == 0) ++pv;
    if (pv == v.size()) {
      bool was_zero = true;
      for (u64 x : cols[j]) was_zero = was_zero && x == 0;
      if (was_zero) el.zero_columns.push_back(j);
      else el.beta[j] = comb;
      continue;
    }
    const u64 si = F.inv(v[pv]);
    for (auto& x : v) x = F.mul(x, si);
    Basis nb{v, pv, std::vector<u64>(el.ind.size() + 1, 0)};
    for (size_t l = 0; l < el.ind.size(); ++l) nb.T[l] = F.mul(F.sub(0, comb[l]), si);
    nb.T[el.ind.size()] = si;
    for (auto& b : basis) b.T.push_back(0);
    el.ind.push_back(j);
    basis.push_back(std::move(nb));
  }
  return el;
}

// Decides on one prime: enough states for every column, then two more at a time until the rank
// stops growing.
ModElimination decide(const Model& m, const Compiled& c, const Field& F, const std::vector<int>& order, u64 seed, int& samples) {
  ModularProgram P(c, F);
  std::mt19937_64 rng(seed);
  Columns cols;
  samples = (m.N() + m.n - 1) / m.n + 2;
  add_samples(m, P, F, rng, samples, cols);
  ModElimination el = eliminate(cols, order, F);
  for (;;) {
    add_samples(m, P, F, rng, 2, cols);
    samples += 2;
    ModElimination more = eliminate(cols, order, F);
    const bool stable = more.ind == el.ind;
    el = std::move(more);
    if (stable) return el;
  }
}

// x mod M (M = p1 p2) to a / b with |a|, b < sqrt(M / 2) (Wang's rational reconstruction).
std::optional<GiNaC::numeric> reconstruct(u128 x, u128 M) {
  i128 r0 = static_cast<i128>(M), r1 = static_cast<i128>(x), t0 = 0, t1 = 1;
  const i128 bound = static_cast<i128>(1) << 61;  // sqrt(M / 2) > 2^61 for M > 2^123
  while (r1 >= bound) {
    i128 q = r0 / r1;
    i128 r2 = r0 - q * r1, t2 = t0 - q * t1;
    r0 = r1, r1 = r2, t0 = t1, t1 = t2;
  }
  if (t1 == 0 || t1 >= bound || t1 <= -bound) return std::nullopt;
  auto num = [](i128 v) {
    const bool neg = v < 0;
    u128 a = neg ? static_cast<u128>(-v) : static_cast<u128>(v);
    std::string digits;
    do {
      digits.insert(digits.begin(), static_cast<char>('0' + static_cast<int>(a % 10)));
      a /= 10;
    } while (a);
    return GiNaC::numeric((neg ? "-" + digits : digits).c_str());
  };
  return num(r1) / num(t1);
}

u128 crt(u64 a1, u64 p1, u64 a2, u64 p2) {
  // x = a1 + p1 * ((a2 - a1) / p1 mod p2)
  Field F2{p2};
  const u64 k = F2.mul(F2.sub(a2 % p2, a1 % p2), F2.inv(p1 % p2));
  return static_cast<u128>(a1) + static_cast<u128>(p1) * k;
}

}  // namespace

std::optional<ColumnDependencies> modular_dependencies(const Model& m, const Program& Y, const std::vector<int>& order) {
  std::optional<Compiled> c = compile(m, Y);
  if (!c) return std::nullopt;
  try {
    const Field F1{kPrimes[0]}, F2{kPrimes[1]}, F3{kPrimes[2]};
    int s1 = 0, s2 = 0;
    ModElimination e1 = decide(m, *c, F1, order, 20260601u, s1), e2 = decide(m, *c, F2, order, 20260602u, s2);
    if (e1.ind != e2.ind || e1.zero_columns != e2.zero_columns) return std::nullopt;
    ColumnDependencies d{e1.ind, std::vector<std::vector<ex>>(m.N()), e1.zero_columns, std::max(s1, s2)};
    const u128 M = static_cast<u128>(F1.p) * F2.p;
    for (int j = 0; j < m.N(); ++j) {
      if (e1.beta[j].empty()) continue;
      for (size_t l = 0; l < e1.beta[j].size(); ++l) {
        std::optional<GiNaC::numeric> b = reconstruct(crt(e1.beta[j][l], F1.p, e2.beta[j][l], F2.p), M);
        if (!b) return std::nullopt;
        d.beta[j].push_back(*b);
      }
    }
    // Verification on a third prime and fresh states: every dependency holds, every zero column
    // is zero, and the independent columns are independent.
    ModularProgram P3(*c, F3);
    std::mt19937_64 rng(20260603u);
    Columns cols;
    add_samples(m, P3, F3, rng, d.samples, cols);
    ModElimination e3 = eliminate(cols, order, F3);
    if (e3.ind != d.independent || e3.zero_columns != d.zero_columns) return std::nullopt;
    for (int j = 0; j < m.N(); ++j) {
      if (d.beta[j].empty()) continue;
      for (size_t l = 0; l < d.beta[j].size(); ++l) {
        u64 b = 0;
        if (!F3.of(GiNaC::ex_to<GiNaC::numeric>(d.beta[j][l]), b) || b != e3.beta[j][l]) return std::nullopt;
      }
    }
    return d;
  } catch (const std::domain_error&) {
    return std::nullopt;
  }
}

}  // namespace dynreg::gen
