// Stage 6: emit. Prints the optimized programs as straight-line C++ (printing only).
#include "emit.hpp"

#include "emit_abi.hpp"
#include "exact_text.hpp"
#include "standard_parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string ops_text(const OpCount& c) { return fmt::format("mul={} add={} calls={}", c.mul, c.add, c.calls); }

// The robot's constants, each printed once at the top of the .cpp under its own name: the robot
// file's `constants`, then the DH lengths a<i>, d<i>, the gear ratios kr<i> and gravity g0.
// A literal of the bodies that has exactly such a value prints as its name. 0.5, 2 and 0.25 are
// never named: the symmetrization and the Coriolis factor 2 produce them too.
using ConstantNames = std::vector<std::pair<std::string, double>>;
ConstantNames robot_constants(const Model& m, const std::vector<AbiFunction>& fns) {
  ConstantNames names;
  // A name the bodies use for their own quantities (s3, c3, t12, Mc3, w3_x) would be shadowed.
  // So would a parameter of a function (g, x, pi ...) and a local of the L D L^T helpers and the
  // composed bodies below (a robot file's constant L or n; pivot3), which -Wshadow reports.
  auto clashes = [&](const std::string& name) {
    if (name.find('_') != std::string::npos) return true;
    for (const char* local : {"n", "B", "L", "LD", "dinv", "y", "Dq", "Dqd", "x", "i", "k"})
      if (name == local) return true;
    for (const auto& f : fns)
      for (const auto& p : f.params)
        if (p.name == name) return true;
    for (const char* prefix : {"s", "c", "t", "Mc", "pivot"}) {
      const size_t k = std::strlen(prefix);
      if (name.size() > k && name.compare(0, k, prefix) == 0 &&
          name.find_first_not_of("0123456789", k) == std::string::npos)
        return true;
    }
    return false;
  };
  auto add = [&](const std::string& name, const ex& value) {
    if (clashes(name)) return;
    ex v = GiNaC::evalf(value);
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return;
    double d = std::fabs(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
    if (d == 0 || d == 1 || d == 0.5 || d == 2 || d == 0.25) return;
    for (const auto& [n, x] : names)
      if (n == name || x == d) return;
    names.emplace_back(name, d);
  };
  for (const auto& [name, value] : m.desc.constants) add(name, value);
  for (int j = 0; j < m.n; ++j) {
    const JointDesc& jd = m.desc.joints[j];
    add(fmt::format("a{}", j + 1), jd.a);
    add(fmt::format("d{}", j + 1), jd.d);
    if (jd.rotor) add(fmt::format("kr{}", j + 1), jd.rotor->gear_ratio);
  }
  for (int k = 0; k < 3; ++k)
    if (!m.gravity[k].is_zero()) add("g0", m.gravity[k]);
  return names;
}

std::string constants_block(const ConstantNames& names, const std::string& file) {
  if (names.empty()) return "";
  std::string c = fmt::format("namespace {{\n// The constants of {}, named once.\n", file);
  for (const auto& [n, v] : names) c += fmt::format("constexpr double {} = {};\n", n, c_double(v));
  return c + "}  // namespace\n";
}

// The sine and cosine every generated function uses, all joint angles at once (joint_trig).
// libm's sin and cos cost about 120 instructions per angle here, more than the arithmetic of a
// 3-DOF regressor; this routine is a fraction of that and agrees with libm within 1 ulp on
// |x| <= 100 (tests/generator/test_sincos.cpp checks 10^6 angles, built with and without AVX2):
// x = k pi/2 + r with pi/2 split into 33 + 33 + 53 bits (k times either 33-bit part is exact for
// |k| < 2^20, and the rest is below 1e-37), r carried as a double-double (r, rl) so that angles
// next to a multiple of pi/2 keep their relative accuracy, Taylor polynomials through r^17 (sin)
// and r^18 (cos) on |r| <= pi/4 (truncation below 1e-19), the rounding of 1 - r^2/2 and the low
// part rl folded back in. k is x 2/pi rounded to the nearest integer by adding 1.5 * 2^52 (which
// leaves k mod 4, the quadrant, in the low bits). Outside [-100, 100] and for non-finite x it is
// libm. With AVX2 (GCC and Clang vector extensions) four angles go through one pass of the same
// operations; otherwise one angle at a time. Not for -ffast-math, which would fold the rounding.
const char* const sincos_source = R"(namespace {
template <class V, class I>
inline void sincos_kernel(V x, V& s, V& c, I& quadrant) {
  const V m = x * 0.63661977236758138 + 6755399441055744.0;  // x 2/pi + 1.5 * 2^52
  const V k = m - 6755399441055744.0;                         // the nearest integer to x 2/pi
  std::memcpy(&quadrant, &m, sizeof m);                       // k mod 4 in the low bits
  const V y = x - k * 1.5707963267341256;                     // pi/2: first 33 bits (exact product)
  const V u = k * 6.077100506303966e-11;                      // the next 33 bits (exact product)
  const V r0 = y - u, b = r0 - y;
  const V e = (y - (r0 - b)) - (u + b);                       // y - u = r0 + e exactly
  const V rl0 = e - k * 2.0222662487959506e-21;               // the next 53 bits
  const V r = r0 + rl0, rl = rl0 - (r - r0);
  const V z = r * r, v = z * r;
  const V ps = 1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
               z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0))))));
  s = r - ((z * (0.5 * rl - v * ps) - rl) + v * (1.0 / 6));
  const V pc = z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 + z * (1.0 / 479001600 +
               z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0))))))));
  const V hz = 0.5 * z, w = 1.0 - hz;
  c = w + (((1.0 - w) - hz) + (z * pc - r * rl));
}

// (Unused where the code is compiled for AVX2: sincos_angles then takes four angles at a time.)
[[maybe_unused]] inline void sincos_of(double x, double& s, double& c) {
  if (!(x >= -100.0 && x <= 100.0)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double sr, cr;
  long long quadrant;
  sincos_kernel(x, sr, cr, quadrant);
  switch (quadrant & 3) {
    case 0: s = sr, c = cr; break;
    case 1: s = cr, c = -sr; break;
    case 2: s = -sr, c = -cr; break;
    default: s = -cr, c = sr; break;
  }
}

#if defined(__AVX2__) && (defined(__GNUC__) || defined(__clang__))
}  // namespace
#include <immintrin.h>
namespace {
typedef double sincos_v4 __attribute__((vector_size(32)));
typedef long long sincos_i4 __attribute__((vector_size(32)));
inline void sincos_of4(const double x[4], double s[4], double c[4]) {
  sincos_v4 X;
  std::memcpy(&X, x, sizeof X);
  const sincos_i4 in = (X >= -100.0) & (X <= 100.0);  // false for NaN
  X = in ? X : 0.0;
  sincos_v4 sr, cr;
  sincos_i4 quadrant;
  sincos_kernel(X, sr, cr, quadrant);
  const sincos_i4 odd = (quadrant & 1) != 0;
  const sincos_v4 sb = odd ? cr : sr, cb = odd ? sr : cr;
  const sincos_v4 S = (quadrant & 2) != 0 ? -sb : sb, C = ((quadrant + 1) & 2) != 0 ? -cb : cb;
  std::memcpy(s, &S, sizeof S);
  std::memcpy(c, &C, sizeof C);
  if (_mm256_movemask_pd(reinterpret_cast<__m256d>(in)) != 0xF)  // some lane is out of range
    for (int i = 0; i < 4; ++i)
      if (!in[i]) s[i] = std::sin(x[i]), c[i] = std::cos(x[i]);
}
#endif

// sin and cos of x[0 .. count-1]; the arrays hold whole blocks of 4 (the emitter pads them).
inline void sincos_angles(const double* x, double* s, double* c, int count) {
#if defined(__AVX2__) && (defined(__GNUC__) || defined(__clang__))
  for (int k = 0; k < count; k += 4) sincos_of4(x + k, s + k, c + k);
#else
  for (int k = 0; k < count; ++k) sincos_of(x[k], s[k], c[k]);
#endif
}
}  // namespace
)";

// Prints one function body from its DAG: one line per named quantity of the program (and per
// shared subexpression, t<k>), under the comment of its block, with the stores. The named steps
// of a shared part are not printed: they are read from the part's struct. A part's helper prints
// the same way, its steps into its struct ("sl.w3_x = ...") and its subexpressions as locals.
class BodyPrinter {
 public:
  // `guard`: a function's status check (AbiGuard), printed before any store; `fname` names the
  // function in internal errors.
  // `part_steps`: per shared part, the nodes of its own DAG that are its named steps, the members
  // a function may read (a part's other subexpressions stay local to whoever computes them).
  BodyPrinter(const Program& p, const OptimizedProgram& o, Print print, const ConstantNames& constants,
              const std::string& holder = "", const AbiGuard* guard = nullptr,
              const std::string& fname = "", const std::vector<std::set<int>>* part_steps = nullptr)
      : p_(p), o_(o), print_(print), constants_(constants), holder_(holder), guard_(guard), fname_(fname),
        part_steps_(part_steps) {
    const auto& nodes = o.dag.nodes();
    uses_.assign(nodes.size(), 0);
    alive_.assign(nodes.size(), 0);
    for (int out : o.outputs)
      if (out >= 0) alive_[out] = 1, uses_[out] += 2;  // outputs are referenced by name
    // The value a guard checks is printed by name too (the outputs read only its reciprocal).
    if (guard_)
      for (size_t k = 0; k < o.step_var.size(); ++k)
        if (p.steps[k].name == guard_->step) {
          const CodeVar& v = o.dag.vars()[o.step_var[k]];
          guard_node_ = v.node, guard_negated_ = v.negated;
        }
    if (guard_ && guard_node_ < 0) throw std::logic_error(fname_ + ": no step " + guard_->step + " to check");
    if (guard_node_ >= 0) alive_[guard_node_] = 1, uses_[guard_node_] += 2;
    for (int id = static_cast<int>(nodes.size()) - 1; id >= 0; --id) {
      if (!alive_[id] || imported(id)) continue;  // an imported node is read, not computed
      const auto& nd = nodes[id];
      if (nd.kind == Dag::Var || nd.kind == Dag::Const) continue;
      if (nd.a >= 0) alive_[nd.a] = 1, ++uses_[nd.a];
      if (nd.b >= 0) alive_[nd.b] = 1, ++uses_[nd.b];
    }
    name_.resize(nodes.size());
    // A step names the node its binding created; an alias (a node that existed already) does not.
    step_of_.assign(nodes.size(), -1);
    for (size_t k = 0; k < o.step_var.size(); ++k) {
      int node = o.dag.vars()[o.step_var[k]].node;
      if (node >= 0 && o.node_step[node] == static_cast<int>(k) && step_of_[node] < 0) step_of_[node] = static_cast<int>(k);
    }
  }

  // The nodes of shared parts this function reads: (part, the part's node).
  std::vector<std::pair<int, int>> reads() const {
    std::vector<std::pair<int, int>> r;
    for (size_t id = 0; id < alive_.size(); ++id)
      if (alive_[id] && imported(static_cast<int>(id))) r.emplace_back(o_.node_part[id], o_.part_node[id]);
    return r;
  }

  // The structs a function reads ("tr", "sl"), in the order of their first use; `part_vars`: the
  // struct of each part.
  std::vector<std::string> holders(const std::vector<std::string>& part_vars) const {
    std::vector<std::string> h;
    auto add = [&](const std::string& v) {
      if (std::find(h.begin(), h.end(), v) == h.end()) h.push_back(v);
    };
    for (size_t id = 0; id < o_.dag.nodes().size(); ++id) {
      if (!alive_[id]) continue;
      if (imported(static_cast<int>(id))) {
        add("tr");  // every helper reads the joints' sines and cosines
        add(part_vars[o_.node_part[id]]);
        continue;
      }
      if (o_.dag.nodes()[id].kind != Dag::Var) continue;
      const CodeVar& cv = o_.dag.vars()[o_.dag.nodes()[id].a];
      if (reads_struct(cv)) add(cv.holder);
    }
    return h;
  }

  // Names the imported nodes: members[part][node] is the member of the part's struct.
  void name_imported(const std::vector<std::map<int, std::string>>& members, const std::vector<std::string>& part_vars) {
    for (size_t id = 0; id < alive_.size(); ++id)
      if (alive_[id] && imported(static_cast<int>(id)))
        name_[id] = part_vars[o_.node_part[id]] + "." + members[o_.node_part[id]].at(o_.part_node[id]);
  }

  // In a helper, after print(): the member of each node it stores, in the order it stores them.
  const std::vector<std::pair<int, std::string>>& members() const { return members_; }

  // Each output is stored as soon as its value is computed, so that no value stays live to the
  // end of the function (fewer registers spilled); the zeros first, in one place. A function with
  // a status check stores after it, at the end. The --naive baseline stores at the end: a store
  // may alias q (double*), and GCC merges the repeated std::sin(q[j]) of the expanded expressions
  // only when no store comes between them.
  std::string print() {
    at_end_ = print_ == Print::naive || guard_;
    find_output_blocks();
    std::string code = guard_ ? "" : zero_lines();
    code += sort_stores();
    for (size_t id = 0; id < o_.dag.nodes().size(); ++id) code += node_lines(static_cast<int>(id));
    code += guard_lines();
    code += at_end_ ? stores_at_end() : open_blocks_to(blocks_.empty() ? -1 : blocks_.back());
    return guard_ ? code + "  return 0;\n" : code;
  }

 private:
  // A program whose outputs have blocks (a regressor: one per link) has its outputs' DAG built
  // block by block (optimize_program), so in node order each block's quantities follow its
  // title: blocks_ are the blocks in order, node_block_ the first block that needs each node.
  void find_output_blocks() {
    const auto& nodes = o_.dag.nodes();
    node_block_.assign(nodes.size(), -1);
    for (size_t k = 0; k < p_.outputs.size() && holder_.empty() && print_ != Print::naive; ++k)
      if (p_.outputs[k].block >= 0) blocks_.push_back(p_.outputs[k].block);
    std::sort(blocks_.begin(), blocks_.end());
    blocks_.erase(std::unique(blocks_.begin(), blocks_.end()), blocks_.end());
    for (int b : blocks_)
      for (size_t k = 0; k < p_.outputs.size(); ++k) {
        if (p_.outputs[k].block != b) continue;
        std::vector<int> todo{o_.outputs[k]};
        while (!todo.empty()) {
          const int id = todo.back();
          todo.pop_back();
          if (id < 0 || node_block_[id] >= 0 || nodes[id].kind == Dag::Var || nodes[id].kind == Dag::Const || imported(id)) continue;
          node_block_[id] = b;
          todo.push_back(nodes[id].a);
          todo.push_back(nodes[id].b);
        }
      }
  }

  // Where each output is stored: with its node (stored_at_), under its block's title (copies_: a
  // copy of an input or member, or a part's subexpression computed there by need()), or right
  // away (the text returned). Nothing when every store comes at the end.
  std::string sort_stores() {
    const auto& nodes = o_.dag.nodes();
    stored_at_.assign(nodes.size(), {});
    copies_.assign(p_.blocks.size(), {});
    std::string code;
    for (size_t k = 0; k < p_.outputs.size() && !at_end_; ++k) {
      const int out = o_.outputs[k];
      if (out < 0) continue;
      const bool computed = nodes[out].kind != Dag::Var && nodes[out].kind != Dag::Const && !imported(out);
      if (!blocks_.empty() && p_.outputs[k].block >= 0 && (!computed || !own(out))) copies_[p_.outputs[k].block].push_back(k);
      else if (computed) stored_at_[out].push_back(k);
      else code += store(k);
    }
    return code;
  }

  // The line of node `id` if it is named (a step, a shared subexpression t<k>, an output's value),
  // after the block titles it opens, and the stores of its outputs.
  std::string node_lines(int id) {
    const Dag::Node& nd = o_.dag.nodes()[id];
    if (!alive_[id] || nd.kind == Dag::Var || nd.kind == Dag::Const || imported(id)) return "";
    const bool step = step_of_[id] >= 0;
    if (!step && uses_[id] < 2) return "";
    if (!own(id) && stored_at_[id].empty()) return "";  // need() prints it where first needed
    std::string code;
    if (id > guard_node_) code += guard_lines();
    const int s = o_.node_step[id];
    if (s >= 0 && p_.steps[s].block != step_block_) {
      step_block_ = p_.steps[s].block;
      if (!p_.blocks[step_block_].empty()) code += fmt::format("  // {}\n", p_.blocks[step_block_]);
    }
    if (s < 0 && own(id) && node_block_[id] >= 0 && !at_end_) code += open_blocks_to(node_block_[id]);
    if (name_[id].empty()) {  // not printed by need() already
      code += need(nd.a);
      code += need(nd.b);
      const std::string t = text(id, 0, false);
      if (holder_.empty() && !step && uses_[id] == 2 && stored_at_[id].size() == 1)  // one output's value alone
        return code + store(stored_at_[id][0], t);
      const std::string local = step ? p_.steps[step_of_[id]].name : fmt::format("t{}", tmp_++);
      if (!holder_.empty() && step) {
        members_.emplace_back(id, local);
        name_[id] = holder_ + "." + local;
        return code + fmt::format("  {} = {};\n", name_[id], t);
      }
      name_[id] = local;
      code += fmt::format("  const double {} = {};\n", name_[id], t);
    }
    for (size_t k : stored_at_[id]) {  // an entry of a later block is stored under its title
      if (opened_ > 0 && p_.outputs[k].block > blocks_[opened_ - 1]) copies_[p_.outputs[k].block].push_back(k);
      else code += store(k);
    }
    return code;
  }

  // A part's subexpression that is not one of its members is computed here, where first needed:
  // the lines of those `id` needs that are not printed yet.
  bool own(int id) const { return id >= static_cast<int>(o_.node_part.size()) || o_.node_part[id] < 0; }
  std::string need(int id) {
    const auto& nodes = o_.dag.nodes();
    if (id < 0 || !name_[id].empty() || nodes[id].kind == Dag::Var || nodes[id].kind == Dag::Const || imported(id)) return "";
    std::string code = need(nodes[id].a);
    code += need(nodes[id].b);
    if (own(id) || uses_[id] < 2) return code;
    const std::string t = text(id, 0, false);
    name_[id] = fmt::format("t{}", tmp_++);
    return code + fmt::format("  const double {} = {};\n", name_[id], t);
  }

  // The titles of the output blocks up to `b` not opened yet, each with its deferred stores.
  std::string open_blocks_to(int b) {
    std::string code;
    for (; opened_ < blocks_.size() && blocks_[opened_] <= b; ++opened_) {
      if (!p_.blocks[blocks_[opened_]].empty()) code += fmt::format("  // {}\n", p_.blocks[blocks_[opened_]]);
      for (size_t k : copies_[blocks_[opened_]]) {
        code += need(o_.outputs[k]);  // before the store, which reads the names need() gives
        code += store(k);
      }
    }
    return code;
  }

  // Every store at the end (after the status check), block by block under the titles.
  std::string stores_at_end() {
    auto block_of = [&](size_t k) { return blocks_.empty() ? -1 : p_.outputs[k].block; };
    std::vector<size_t> order;
    for (size_t k = 0; k < p_.outputs.size(); ++k)
      if (o_.outputs[k] >= 0) order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return block_of(a) < block_of(b); });
    std::string code;
    int block = -1;
    for (size_t k : order) {
      if (block_of(k) != block) {  // a new output block (block -1, untitled, comes first)
        block = block_of(k);
        if (!p_.blocks[block].empty()) code += fmt::format("  // {}\n", p_.blocks[block]);
      }
      code += need(o_.outputs[k]);
      code += store(k);
    }
    return code;
  }

  // The outputs that are exactly zero at every state, in one place: a run of consecutive entries
  // of an array is filled at once.
  std::string zero_lines() const {
    struct Entry {
      std::string array;
      long index;
      size_t k;
    };
    std::vector<Entry> zeros;
    for (size_t k = 0; k < p_.outputs.size(); ++k) {
      if (o_.outputs[k] >= 0) continue;
      const std::string& lhs = p_.outputs[k].lhs;
      const size_t open = lhs.find('[');
      long index = -1;
      if (open != std::string::npos && lhs.back() == ']') index = std::stol(lhs.substr(open + 1, lhs.size() - open - 2));
      zeros.push_back(Entry{open == std::string::npos ? lhs : lhs.substr(0, open), index, k});
    }
    if (zeros.empty()) return "";
    std::string code = "  // the entries that are zero at every state\n";
    for (size_t a = 0; a < zeros.size();) {
      size_t b = a + 1;
      while (b < zeros.size() && zeros[a].index >= 0 && zeros[b].array == zeros[a].array && zeros[b].index == zeros[b - 1].index + 1) ++b;
      if (b - a < 2) {
        for (size_t z = a; z < b; ++z) code += store(zeros[z].k);
      } else {
        const std::string& first = p_.outputs[zeros[a].k].comment;
        std::string last = p_.outputs[zeros[b - 1].k].comment;
        const size_t cut = first.rfind(", ");
        if (cut != std::string::npos && last.compare(0, cut + 2, first, 0, cut + 2) == 0) last = last.substr(cut + 2);
        code += fmt::format("  std::fill_n({}{}, {}, 0.0);{}\n", zeros[a].array, zeros[a].index ? fmt::format(" + {}", zeros[a].index) : "",
                            b - a, first.empty() ? "" : "  // " + first + " .. " + last);
      }
      a = b;
    }
    return code;
  }

  // The status check, once, right after the node it checks: nothing is stored before it, and
  // everything that reads the reciprocal comes after it (var_text checks).
  std::string guard_lines() {
    if (!guard_ || guard_done_) return "";
    guard_done_ = true;
    const AbiGuard& g = *guard_;
    const std::string v = text(guard_node_, 3, false);  // the node may stand for the step negated
    return fmt::format("  if (!(std::fabs({0}) >= {1})) return 1;  // singular, or not a number: nothing stored\n"
                       "  const double {2} = {3}1.0 / {0};\n", v, g.threshold, g.reciprocal, guard_negated_ ? "-" : "") + zero_lines();
  }

  // Of a part's nodes, a function reads only the part's named steps from its struct; it computes
  // the others itself (the compiler sees the inlined helper and shares them again). Variables
  // and constants are the part's and the function's alike: they are not read from the struct.
  bool imported(int id) const {
    if (own(id)) return false;
    const Dag::Kind k = o_.dag.nodes()[id].kind;
    return k != Dag::Var && k != Dag::Const && part_steps_ && (*part_steps_)[o_.node_part[id]].count(o_.part_node[id]);
  }

  // Output k's store, of its value's text (by default its name, or 0.0).
  std::string store(size_t k, const std::string& value = "") const {
    const int out = o_.outputs[k];
    const Output& o = p_.outputs[k];
    return fmt::format("  {} = {};{}\n", o.lhs, !value.empty() ? value : out < 0 ? std::string("0.0") : text(out, 0, false),
                       o.comment.empty() ? "" : "  // " + o.comment);
  }

  // --naive prints the sines and cosines of a function's own expressions inline (std::sin(q[1])),
  // as the baseline it is; a helper reads them from tr (it has no q).
  bool reads_struct(const CodeVar& cv) const {
    return !cv.holder.empty() && !(print_ == Print::naive && cv.kind != CodeVar::input && holder_.empty());
  }

  std::string constant_text(double v) const {
    if (print_ == Print::optimized)
      for (const auto& [n, x] : constants_)
        if (x == v) return n;
    return c_double(v);
  }

  std::string var_text(int v) const {
    const CodeVar& cv = o_.dag.vars()[v];
    if (guard_ && cv.c_name == guard_->reciprocal && !guard_done_)
      throw std::logic_error(fname_ + ": " + cv.c_name + " used before the check of " + guard_->step);
    if (reads_struct(cv)) return cv.holder + "." + cv.c_name;
    if (cv.kind == CodeVar::input || print_ == Print::optimized) return cv.c_name;
    return fmt::format("std::{}({})", cv.kind == CodeVar::sine ? "sin" : "cos", cv.angle.front().second);
  }

  // prec: 3 atom, 2 product, 1 sum
  std::string text(int id, int prec, bool right_of_sub) const {
    const auto& nd = o_.dag.nodes()[id];
    if (!name_[id].empty()) return name_[id];
    switch (nd.kind) {
      case Dag::Const: return constant_text(nd.value);
      case Dag::Var: return var_text(nd.a);
      case Dag::Neg: return "-(" + text(nd.a, 0, false) + ")";
      case Dag::Mul: {
        std::string s = text(nd.a, 2, false) + " * " + text(nd.b, 3, false);
        return prec > 2 ? "(" + s + ")" : s;
      }
      case Dag::Add:
      case Dag::Sub: {
        std::string s = text(nd.a, 1, false) + (nd.kind == Dag::Add ? " + " : " - ") + text(nd.b, 1, nd.kind == Dag::Sub);
        return (prec > 1 || right_of_sub) ? "(" + s + ")" : s;
      }
    }
    return "";
  }

  const Program& p_;
  const OptimizedProgram& o_;
  Print print_;
  const ConstantNames& constants_;
  std::string holder_;
  const AbiGuard* guard_;
  std::string fname_;
  const std::vector<std::set<int>>* part_steps_;
  std::vector<std::pair<int, std::string>> members_;
  std::vector<int> uses_, step_of_;
  int guard_node_ = -1;  // the node the guard checks (-1: no guard), standing for the step negated or not
  bool guard_negated_ = false;
  bool guard_done_ = false;
  // print()'s state: every store at the end; the output blocks; where each output is stored; the
  // next t<k>, the step block and the output blocks printed so far.
  bool at_end_ = false;
  std::vector<int> blocks_, node_block_;
  std::vector<std::vector<size_t>> copies_, stored_at_;
  int tmp_ = 0, step_block_ = -1;
  size_t opened_ = 0;
  std::vector<char> alive_;
  std::vector<std::string> name_;
};

std::string camel_case(const std::string& snake) {
  std::string r;
  bool up = true;
  for (char ch : snake) {
    if (ch == '_') {
      up = true;
      continue;
    }
    r += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    up = false;
  }
  return r;
}

std::string member_lines(const std::vector<std::string>& names) {
  std::string code, line = "  double";
  for (size_t k = 0; k < names.size(); ++k) {
    std::string item = " " + names[k] + (k + 1 < names.size() ? "," : ";");
    if (line.size() + item.size() > 100) code += line + "\n", line = "        ";
    line += item;
  }
  return code + line + "\n";
}

// The functions that call shared parts read them from structs filled once per call by inline
// helpers: JointTrig tr (the sine and cosine of every revolute joint), then one struct per part.
// The helpers are always inlined, so the compiler still sees each function whole (the structs
// live in registers, and what a function does not read is not computed); the source says each
// quantity once.
struct SharedSource {
  const std::vector<AbiHelper>& helpers;
  const std::vector<OptimizedProgram>& parts;
  std::vector<std::string> part_vars;              // per helper: its struct variable
  std::vector<std::vector<std::string>> readers;   // per helper: the functions that read it
  std::vector<std::map<int, std::string>> members;  // per helper: node -> member, once printed
  bool trig_read = false;                          // some function reads JointTrig

  std::string calls(const std::vector<std::string>& holders) const {
    if (holders.empty()) return "";
    std::string code = "  JointTrig tr;\n  joint_trig(q, tr);\n";
    for (const AbiHelper& h : helpers) {
      if (std::find(holders.begin(), holders.end(), h.part.var) == holders.end()) continue;
      std::string args = "tr";
      for (const AbiParam& a : h.params) args += ", " + a.name;
      code += fmt::format("  {} {};\n  {}({}, {});\n", camel_case(h.part.name), h.part.var, h.part.name, args, h.part.var);
    }
    return code;
  }

  std::string joint_trig(const Model& m) const {
    std::vector<std::string> trig;
    std::vector<int> rev;
    for (int j = 0; j < m.n; ++j)
      if (m.revolute(j)) rev.push_back(j), trig.push_back(fmt::format("s{}", j + 1)), trig.push_back(fmt::format("c{}", j + 1));
    std::string c = "// The sine and cosine of every revolute joint angle, once per call.\nstruct JointTrig {\n" + member_lines(trig) + "};\n";
    c += fmt::format("DYNREG_SHARED void joint_trig(const double q[{}], JointTrig& tr) {{\n", m.n);
    const size_t padded = (rev.size() + 3) / 4 * 4;  // whole blocks of 4 angles
    std::string x;
    for (size_t k = 0; k < padded; ++k) x += (k ? ", " : "") + (k < rev.size() ? fmt::format("q[{}]", rev[k]) : std::string("0.0"));
    c += fmt::format("  const double x[{}] = {{{}}};\n  double s[{}], c[{}];\n  sincos_angles(x, s, c, {});\n", padded, x, padded,
                     padded, rev.size());
    for (size_t k = 0; k < rev.size(); ++k) c += fmt::format("  tr.s{0} = s[{1}], tr.c{0} = c[{1}];\n", rev[k] + 1, k);
    return c + "}\n";
  }

  // Prints the helpers (and records the member of every node they store, for the readers).
  std::string definitions(const Model& m, const std::string& r, Print print, const ConstantNames& constants) {
    if (!trig_read) return "";
    std::string c = "\nnamespace {\n#ifndef DYNREG_SHARED\n#if defined(__GNUC__)\n"
                    "#define DYNREG_SHARED inline __attribute__((always_inline))\n#else\n#define DYNREG_SHARED inline\n#endif\n#endif\n\n";
    c += joint_trig(m);
    for (size_t k = 0; k < helpers.size(); ++k) {
      if (readers[k].empty()) continue;
      const AbiHelper& h = helpers[k];
      BodyPrinter body(h.part.program, parts[k], print, constants, h.part.var);
      const std::string code = body.print();
      std::vector<std::string> names;
      for (const auto& [node, name] : body.members()) names.push_back(name), members[k][node] = name;
      std::string who;
      for (const auto& f : readers[k]) who += (who.empty() ? "" : ", ") + r + "_" + f;
      const std::string type = camel_case(h.part.name);
      c += fmt::format("\n// {}: {}.\n// Read by {}.\n"
                       "struct {} {{\n{}}};\n", h.part.name, h.part.title, who, type, member_lines(names));
      std::string params = "const JointTrig& tr";
      for (const AbiParam& a : h.params) params += fmt::format(", const double {}[{}]", a.name, a.size());
      c += fmt::format("DYNREG_SHARED void {}({}, {}& {}) {{\n{}}}\n", h.part.name, params, type, h.part.var, code);
    }
    return c + "}  // namespace\n";
  }
};

// The robot file's joint limits as array initializers, one macro per kind that any joint gives
// (double lo[] = <r>_POSITION_MIN;), HUGE_VAL for a joint without it. Nothing without limits.
std::string joint_limits_block(const Model& m, const std::string& r) {
  using Get = std::optional<double> JointLimits::*;
  const std::pair<const char*, Get> kinds[] = {{"POSITION_MIN", &JointLimits::position_min},
                                               {"POSITION_MAX", &JointLimits::position_max},
                                               {"VELOCITY_LIMIT", &JointLimits::velocity},
                                               {"ACCELERATION_LIMIT", &JointLimits::acceleration},
                                               {"EFFORT_LIMIT", &JointLimits::effort}};
  std::string body;
  bool huge = false;
  for (const auto& [name, get] : kinds) {
    std::string items;
    bool any = false;
    for (int j = 0; j < m.n; ++j) {
      const auto& l = m.desc.joints[j].limits;
      const std::optional<double> v = l ? (*l).*get : std::nullopt;
      any = any || v.has_value();
      huge = huge || !v;
      items += (j ? ", " : "") + (v ? c_double(*v) : get == &JointLimits::position_min ? "-HUGE_VAL" : "HUGE_VAL");
    }
    if (any) body += fmt::format("#define {}_{} {{{}}}\n", r, name, items);
  }
  if (body.empty()) return "";
  return "/* Joint limits of the robot file, per joint (SI: rad or m, /s, /s^2, N m or N); HUGE_VAL where a\n"
         "   joint gives none. Array initializers: double lo[] = " + r + "_POSITION_MIN; */\n" +
         (huge ? "#include <math.h>\n" : "") + body + "\n";
}

// The comment block every file starts with.
std::string file_header(const Model& m, const BaseParameters& bp, const std::vector<FunctionStats>& stats, const std::string& r,
                        const EmitOptions& opt) {
  const int n = m.n, N = m.N(), p = bp.p();
  std::string file_base = m.desc.file.substr(m.desc.file.find_last_of('/') + 1);
  std::string head;
  head += fmt::format("// Generated by dynreg {} from {} (sha256 {}).\n", DYNREG_VERSION, file_base, m.desc.file_sha256);
  head += fmt::format("// DO NOT EDIT: regenerate with `dynreg generate {} -o <dir>`{}.\n", file_base,
                      opt.print == Print::optimized ? "" : " --naive");
  head += "//\n";
  head += fmt::format("// Robot '{}': n = {} joints ({}), {} standard parameters theta, {} base parameters pi.\n", m.name, n,
                      m.desc.convention == Convention::standard_dh   ? "standard DH"
                      : m.desc.convention == Convention::modified_dh ? "modified DH"
                                                                     : "general joint frames",
                      N, p);
  head += "// Joint variables q: rad (revolute) or m (prismatic). All arrays are row-major.\n";
  bool fr = false, offsets = false;
  for (int j = 0; j < n; ++j) fr = fr || m.viscous_index[j] >= 0 || m.coulomb_index[j] >= 0, offsets = offsets || m.offset_index[j] >= 0;
  if (fr)
    head += "// Friction columns: fv<j> multiplies sigma_j (qd_j in regressor_id), fc<j> multiplies\n"
            "// sign(qd_j) with sign(0) = 0. Friction is in the regressors only, not in B, C, g.\n";
  if (offsets) head += "// Offset columns: fo<j>, a constant torque offset of joint j (current sensing's bias), multiplies 1.\n";
  head += fmt::format("// Inertial reference point of link i: origin of frame {}, axes of frame i.\n",
                      m.desc.reference == InertialReference::own_frame ? "i" : "i-1");
  head += "// Every function is a recursive formulation printed as straight-line code: Newton-Euler\n"
          "// (the Slotine-Li form by symmetrizing its velocity products, which gives Christoffel's\n"
          "// C), composite rigid bodies for B, forward composition for the kinematics.\n";
  head += "//\n// Standard parameters theta (per link: m, first moments m*c, inertia tensor elements with\n"
          "// Ixy = -int xy dm, about the reference point; then rotor inertias I_m in joint order):\n";
  std::string line = "//  ";
  for (int j = 0; j < N; ++j) {
    std::string item = fmt::format(" {}:{}", j, m.theta_names[j]);
    if (line.size() + item.size() > 98) head += line + "\n", line = "//  ";
    line += item;
  }
  head += line + "\n";
  head += fmt::format("//\n// Base parameters pi = P theta ({}):\n",
                      bp.declared ? "declared in the robot file, verified minimal" : "found automatically, exact");
  for (int i = 0; i < p; ++i) {
    head += fmt::format("//   {:>5} = {}\n", bp.names[i], linear_combination_text(m, bp.P, i));
    if (bp.declared) head += fmt::format("//           (declared as {})\n", m.desc.declared_base[i].text);
  }
  if (!bp.unidentifiable.empty()) {
    std::string s;
    for (int j : bp.unidentifiable) s += " " + m.theta_names[j];
    head += "// Standard parameters with no effect on the dynamics:" + s + "\n";
  }
  head += "//\n// Operation counts per call (mul, add = additions and subtractions, calls = sin/cos), as\n"
          "// derived (every step of the program expanded, nothing shared) and after optimization\n"
          "// (Horner, common subexpressions, each sin/cos once):\n";
  for (const auto& st : stats)
    head += fmt::format("// ops {:<34} before {:<32} after {}\n", r + "_" + st.name, ops_text(st.before), ops_text(st.after));
  return head;
}

std::string return_type(const AbiFunction& f) { return f.returns_status() ? "int" : "void"; }

// Whether printed code names the identifier `id` (as a whole word).
bool names_identifier(const std::string& code, const std::string& id) {
  const auto word = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; };
  for (size_t at = code.find(id); at != std::string::npos; at = code.find(id, at + 1))
    if ((at == 0 || !word(code[at - 1])) && (at + id.size() == code.size() || !word(code[at + id.size()]))) return true;
  return false;
}

// "(void)q;" for each input the printed body never names (SCARA's gravity does not depend on q),
// so that -Wextra's unused-parameter warning stays out of the users' builds.
std::string unread_inputs(const AbiFunction& f, const std::string& code) {
  std::string out;
  for (const AbiParam& p : f.params)
    if (p.direction == AbiParam::in && !names_identifier(code, p.name))
      out += fmt::format("  (void){};  // not read: the outputs do not depend on it\n", p.name);
  return out;
}

// The named constants the printed code uses (a constant no body names would be an unused
// variable to clang's -Wall).
ConstantNames used_constants(const ConstantNames& names, const std::string& code) {
  ConstantNames used;
  for (const auto& nv : names)
    if (names_identifier(code, nv.first)) used.push_back(nv);
  return used;
}

// B = L D L^T and its solves at the robot's fixed n, for the composed bodies below, printed
// unrolled (every index a constant: no loop control, and the compiler keeps the entries in
// registers). Printed once, before the first of them.
std::string ldlt_helpers(int n) {
  auto at = [n](int i, int j) { return i * n + j; };
  std::string f = fmt::format(
      "\nnamespace {{\n"
      "// B = L D L^T, L unit lower triangular (only its strict lower part is written), dinv = 1 / D;\n"
      "// false, at the first pivot that is not positive (or not a number): B is not positive definite.\n"
      "// LD = L D, row by row: LD_ij = B_ij - sum_k<j L_ik LD_jk, L_ij = LD_ij / d_j (pivotj = d_j).\n"
      "bool ldlt_factor(const double B[{0}], double L[{0}], double dinv[{1}]) {{\n"
      "  double LD[{0}];\n",
      n * n, n);
  for (int j = 0; j < n; ++j) {
    std::string d = fmt::format("B[{}]", at(j, j));
    for (int k = 0; k < j; ++k) d += fmt::format(" - L[{}] * LD[{}]", at(j, k), at(j, k));
    // "pivot": a name no robot constant takes (d3 would shadow the DH constant d3).
    f += fmt::format("  const double pivot{0} = {1};\n  if (!(pivot{0} > 0.0)) return false;\n  dinv[{2}] = 1.0 / pivot{0};\n", j, d, j);
    for (int i = j + 1; i < n; ++i) {
      std::string e = fmt::format("B[{}]", at(i, j));
      for (int k = 0; k < j; ++k) e += fmt::format(" - L[{}] * LD[{}]", at(i, k), at(j, k));
      f += fmt::format("  LD[{}] = {};\n  L[{}] = LD[{}] * dinv[{}];\n", at(i, j), e, at(i, j), at(i, j), j);
    }
  }
  f += "  return true;\n}\n";
  f += fmt::format("// y <- B^-1 y with the factors: L z = y, then L^T x = D^-1 z.\n"
                   "void ldlt_solve(const double L[{}], const double dinv[{}], double y[{}]) {{\n", n * n, n, n);
  for (int i = 1; i < n; ++i) {
    std::string e;
    for (int k = 0; k < i; ++k) e += fmt::format(" - L[{}] * y[{}]", at(i, k), k);
    f += fmt::format("  y[{}] = y[{}]{};\n", i, i, e);
  }
  for (int i = n - 1; i >= 0; --i) {
    std::string e;
    for (int k = i + 1; k < n; ++k) e += fmt::format(" - L[{}] * y[{}]", at(k, i), k);
    f += fmt::format("  y[{}] = y[{}] * dinv[{}]{};\n", i, i, i, e);
  }
  f += "}\n}  // namespace\n";
  return f;
}

// The start of both composed bodies: B = L D L^T (returning 1, the outputs untouched, when a
// pivot is not positive), then y = qdd = B^-1 (tau - h), h = C qd + g + friction, from the
// generated mass_matrix and nonlinear_effects.
std::string forward_dynamics_solve(const std::string& r, int n, const std::string& more_locals) {
  return fmt::format(
      "  // B(q) qdd = tau - h(q, qd), h = C qd + g + friction: {0}_mass_matrix, {0}_nonlinear_effects.\n"
      "  constexpr int n = {1};\n"
      "  double B[n * n], L[n * n], dinv[n], y[n]{2};\n"
      "  {0}_mass_matrix(q, pi, B);\n"
      "  if (!ldlt_factor(B, L, dinv)) return 1;  // outputs untouched\n"
      "  {0}_nonlinear_effects(q, qd, pi, y);\n"
      "  for (int i = 0; i < n; ++i) y[i] = tau[i] - y[i];\n"
      "  ldlt_solve(L, dinv, y);\n",
      r, n, more_locals);
}

// The body of forward dynamics (abi::Body::mass_matrix_solve).
std::string mass_matrix_solve_body(const std::string& r, int n) {
  return forward_dynamics_solve(r, n, "") + "  std::copy(y, y + n, qdd);\n  return 0;\n";
}

// The body of the forward dynamics' derivatives (abi::Body::forward_dynamics_derivatives): qdd as
// forward_dynamics computes it, then, since tau = ID(q, qd, qdd(q, qd, tau)) identically,
// dqdd/dq = -B^-1 dtau/dq and dqdd/dqd = -B^-1 dtau/dqd at that qdd, and dqdd/dtau = B^-1.
std::string forward_dynamics_derivatives_body(const std::string& r, int n) {
  return forward_dynamics_solve(r, n, ", Dq[n * n], Dqd[n * n], x[n]") +
         fmt::format(
             "  // The derivatives of inverse dynamics at (q, qd, qdd), each column solved with the same factors.\n"
             "  {0}_inverse_dynamics_derivatives(q, qd, y, pi, Dq, Dqd);\n"
             "  for (int k = 0; k < n; ++k) {{\n"
             "    for (int i = 0; i < n; ++i) x[i] = -Dq[i * n + k];\n"
             "    ldlt_solve(L, dinv, x);\n"
             "    for (int i = 0; i < n; ++i) dqdd_dq[i * n + k] = x[i];\n"
             "    for (int i = 0; i < n; ++i) x[i] = -Dqd[i * n + k];\n"
             "    ldlt_solve(L, dinv, x);\n"
             "    for (int i = 0; i < n; ++i) dqdd_dqd[i * n + k] = x[i];\n"
             "    for (int i = 0; i < n; ++i) x[i] = i == k ? 1.0 : 0.0;\n"
             "    ldlt_solve(L, dinv, x);\n"
             "    for (int i = 0; i < n; ++i) dqdd_dtau[i * n + k] = x[i];\n"
             "  }}\n"
             "  std::copy(y, y + n, qdd);\n"
             "  return 0;\n",
             r);
}

// <robot>_<MACRO>: the address of a function not every robot has, or 0 (with the reason).
std::string model_macros(const std::vector<AbiFunction>& fns, const std::string& r) {
  std::string h;
  for (const auto& f : fns) {
    if (f.entry->availability == abi::Availability::every_robot) continue;
    const std::string macro = abi::absent_macro(*f.entry);
    if (f.absent.empty()) h += fmt::format("#define {}_{} (&{}_{})\n", r, macro, r, f.name);
    else h += fmt::format("/* {}_{}: not emitted ({}). */\n#define {}_{} 0\n", r, f.name, f.absent, r, macro);
  }
  return h.empty() ? h : "/* For the runtime's RobotModel (robot_model.hpp): functions not every robot has. */\n" + h + "\n";
}

std::string c_header(const std::string& head, const Model& m, const BaseParameters& bp, const std::vector<AbiFunction>& fns,
                     const std::string& r) {
  std::string guard = "DYNREG_GENERATED_" + r + "_H";
  for (auto& ch : guard) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::string h = head;
  h += fmt::format("#ifndef {0}\n#define {0}\n\n", guard);
  h += fmt::format("#define {}_DOF {}\n#define {}_NUM_BASE_PARAMS {}\n#define {}_NUM_STD_PARAMS {}\n\n", r, m.n, r, bp.p(), r, m.N());
  h += joint_limits_block(m, r);
  h += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  h += "/* Names of the base parameters pi and of the standard parameters theta, in order. */\n";
  h += fmt::format("extern const char* const {}_base_parameter_names[{}];\n", r, bp.p());
  h += fmt::format("extern const char* const {}_standard_parameter_names[{}];\n\n", r, m.N());
  for (const auto& f : fns) {
    if (!f.absent.empty()) continue;
    std::istringstream is(f.doc);
    std::string line;
    while (std::getline(is, line)) h += "/* " + line + " */\n";
    h += fmt::format("{} {}_{}({});\n\n", return_type(f), r, f.name, f.signature());
  }
  h += model_macros(fns, r);
  h += robot_model_struct();
  h += fmt::format("\n/* Every function above, with the robot's name, sizes and parameter names, as one table. */\n"
                   "const struct dynreg_robot_model* {}_robot_model(void);\n\n", r);
  h += fmt::format("/* The sine and cosine the functions above use: within 1 ulp of libm's for |x| <= 100\n"
                   "   (tested), libm's outside. */\nvoid {}_sincos(double x, double* s, double* c);\n\n", r);
  h += "#ifdef __cplusplus\n}  /* extern \"C\" */\n#endif\n\n#endif\n";
  return h;
}

// <robot>_robot_model(): the table of every function of the ABI table, with names and shapes
// at the robot's sizes (an absent function: null, with the reason).
std::string function_table(const Model& m, const BaseParameters& bp, const std::vector<AbiFunction>& fns, const std::string& r) {
  std::string c = "\n// The function table (dynreg_robot_model, the runtime's RobotModel): every function above\n"
                  "// with its arguments' shapes at this robot's sizes.\nnamespace {\n";
  std::string list, pointers;
  for (const AbiFunction& f : fns) {
    if (f.absent.empty()) {
      std::string args;
      for (const AbiParam& p : f.params)
        args += fmt::format("{}{{\"{}\", {}, {}, {}}}", args.empty() ? "" : ", ", p.name, p.rows, p.cols, p.direction == AbiParam::out ? 1 : 0);
      c += fmt::format("const dynreg_abi_argument abi_{}_arguments[] = {{{}}};\n", f.name, args);
      list += fmt::format("    {{\"{}\", nullptr, {}, {}, abi_{}_arguments}},\n", f.name, f.returns_status() ? 1 : 0, f.params.size(), f.name);
      pointers += fmt::format("    &{}_{},\n", r, f.name);
    } else {
      list += fmt::format("    {{\"{}\", \"{}\", {}, 0, nullptr}},\n", f.name, f.absent, f.entry->returns_status() ? 1 : 0);
      pointers += "    nullptr,\n";
    }
  }
  c += fmt::format("const dynreg_abi_function abi_functions[] = {{\n{}}};\n", list);
  // What each theta_k is, from the model's layout (standard_parameters.hpp).
  std::vector<std::string> layout(static_cast<size_t>(m.N()));
  for (int i = 0; i < m.n; ++i)
    for (int k = 0; k < theta_layout::per_link; ++k)
      layout[theta_layout::index(i, theta_layout::Component(k))] = fmt::format("{{DYNREG_THETA_LINK, {}, {}}}", i, k);
  for (int j = 0; j < m.n; ++j) {
    if (m.rotor_index[j] >= 0) layout[m.rotor_index[j]] = fmt::format("{{DYNREG_THETA_ROTOR, {}, 0}}", j);
    if (m.viscous_index[j] >= 0) layout[m.viscous_index[j]] = fmt::format("{{DYNREG_THETA_VISCOUS, {}, 0}}", j);
    if (m.coulomb_index[j] >= 0) layout[m.coulomb_index[j]] = fmt::format("{{DYNREG_THETA_COULOMB, {}, 0}}", j);
    if (m.offset_index[j] >= 0) layout[m.offset_index[j]] = fmt::format("{{DYNREG_THETA_OFFSET, {}, 0}}", j);
  }
  std::string lay;
  for (size_t k = 0; k < layout.size(); ++k) lay += (k % 4 ? " " : "\n    ") + layout[k] + ",";
  c += fmt::format("const dynreg_standard_parameter abi_layout[] = {{{}\n}};\n", lay);
  std::string P;
  int entries = 0;
  for (int b = 0; b < bp.p(); ++b)
    for (int j = 0; j < m.N(); ++j) {
      if (bp.P(b, j).is_zero()) continue;
      const double v = exact::to_double(bp.P(b, j));
      P += fmt::format("{}{{{}, {}, {}}},", entries % 4 ? " " : "\n    ", b, j, v);
      ++entries;
    }
  c += fmt::format("const dynreg_base_map_entry abi_base_map[] = {{{}\n}};\n", P);
  c += fmt::format("const dynreg_robot_model abi_model = {{\n    DYNREG_ABI_FINGERPRINT, \"{}\", {}, {}, {}, {}_base_parameter_names, {}_standard_parameter_names,\n"
                   "    abi_layout, {}, abi_base_map,\n"
                   "    {}, abi_functions,\n{}}};\n}}  // namespace\n\n"
                   "const struct dynreg_robot_model* {}_robot_model(void) {{ return &abi_model; }}\n",
                   r, m.n, bp.p(), m.N(), r, r, entries, fns.size(), pointers.substr(0, pointers.size() - 2) + "\n", r);
  return c;
}

std::string eigen_layer(const std::string& head, const Model& m, const BaseParameters& bp, const std::vector<AbiFunction>& fns,
                        const std::string& r) {
  std::string e = head;
  e += fmt::format("#pragma once\n\n#include \"{}.h\"\n\n#include <Eigen/Core>\n\nnamespace dynreg::generated::{} {{\n\n", r, r);
  e += fmt::format("constexpr int dof = {}, num_base = {}, num_std = {};\n", m.n, bp.p(), m.N());
  e += "// Row-major like the C ABI (Eigen forbids row-major storage for a single column).\n";
  e += "template <int R, int C>\nusing Mat = Eigen::Matrix<double, R, C, (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor>;\n";
  e += "using Joints = Eigen::Matrix<double, dof, 1>;\nusing Base = Eigen::Matrix<double, num_base, 1>;\n"
       "using Standard = Eigen::Matrix<double, num_std, 1>;\nusing Point = Eigen::Matrix<double, 3, 1>;\n\n";
  for (const auto& f : fns) {
    if (!f.absent.empty()) continue;
    const AbiParam& res = f.params.back();
    int outs = 0;
    std::string args, call;
    for (const auto& p : f.params) {
      outs += p.direction == AbiParam::out;
      if (&p == &res) continue;
      const std::string type = p.size() == 0 ? p.eigen + " " : p.direction == AbiParam::out ? p.eigen + "& " : "const " + p.eigen + "& ";
      args += fmt::format("{}{}{}", args.empty() ? "" : ", ", type, p.name);
      call += p.size() == 0 ? p.name + ", " : p.name + ".data(), ";
    }
    if (outs > 1) {  // several outputs: references, like the last
      e += fmt::format("inline {0} {1}({2}, {3}& {4}) {{ {5}{6}_{1}({7}{4}.data()); }}\n", return_type(f), f.name, args, res.eigen,
                       res.name, f.returns_status() ? "return " : "", r, call);
      continue;
    }
    if (f.returns_status()) {  // the status is the result; the output is a reference, untouched on 1
      e += fmt::format("inline int {0}({1}, {2}& {3}) {{ return {4}_{0}({5}{3}.data()); }}\n", f.name, args, res.eigen, res.name, r,
                       call);
      continue;
    }
    e += fmt::format("inline {0} {1}({2}) {{\n  {0} {3};\n  {4}_{1}({5}{3}.data());\n  return {3};\n}}\n", res.eigen, f.name, args,
                     res.name, r, call);
  }
  e += fmt::format("\n}}  // namespace dynreg::generated::{}\n", r);
  return e;
}

}  // namespace

std::string linear_combination_text(const Model& m, const matrix& P, int row) {
  std::string s;
  for (int j = 0; j < m.N(); ++j) {
    ex c = P(row, j);
    if (c.is_zero()) continue;
    std::string term;
    bool neg = false;
    if (GiNaC::is_a<GiNaC::numeric>(c)) {
      GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(c);
      neg = v.is_negative();
      if (neg) v = -v;
      term = v.is_equal(1) ? m.theta_names[j] : exact::text(v) + "*" + m.theta_names[j];
    } else {
      term = "(" + exact::text(c) + ")*" + m.theta_names[j];
    }
    if (s.empty()) s = neg ? "-" + term : term;
    else s += (neg ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}

GeneratedCode emit_code(const Model& m, const BaseParameters& bp, const std::vector<AbiFunction>& fns,
                        const std::vector<OptimizedProgram>& code, const std::vector<AbiHelper>& helpers,
                        const std::vector<OptimizedProgram>& parts, const EmitOptions& opt) {
  const std::string r = m.name + opt.name_suffix;
  GeneratedCode gc;
  for (size_t f = 0; f < fns.size(); ++f)  // (a composed body has no program: no counts of its own)
    if (fns[f].absent.empty() && fns[f].body == abi::Body::program)
      gc.stats.push_back(FunctionStats{fns[f].name, code[f].before, code[f].after});
  const std::string head = file_header(m, bp, gc.stats, r, opt);

  std::string c = head;
  c += fmt::format("#include \"{}.h\"\n\n#include <algorithm>\n#include <cmath>\n#include <cstring>\n\n", r);
  const ConstantNames constants = opt.print == Print::optimized ? robot_constants(m, fns) : ConstantNames{};
  const size_t constants_at = c.size();  // the block goes here once the bodies are printed
  c += sincos_source;
  c += fmt::format("const char* const {}_base_parameter_names[{}] = {{", r, bp.p());
  for (int i = 0; i < bp.p(); ++i) c += fmt::format("{}\"{}\"", i ? ", " : "", bp.names[i]);
  c += "};\n";
  c += fmt::format("const char* const {}_standard_parameter_names[{}] = {{", r, m.N());
  for (int j = 0; j < m.N(); ++j) c += fmt::format("{}\"{}\"", j ? ", " : "", m.theta_names[j]);
  c += "};\n";
  // Which functions read which part decides which helpers are printed (and the "Read by" line);
  // the helpers are printed first, then the functions read the members (steps) they stored.
  const size_t nh = helpers.size();
  SharedSource shared{helpers, parts, {}, std::vector<std::vector<std::string>>(nh), std::vector<std::map<int, std::string>>(nh)};
  for (const AbiHelper& h : helpers) shared.part_vars.push_back(h.part.var);
  // The members a function may read from a helper's struct: the part's named steps.
  std::vector<std::set<int>> part_steps(parts.size());
  for (size_t k = 0; k < parts.size(); ++k)
    for (size_t j = 0; j < parts[k].step_var.size(); ++j) {
      const int node = parts[k].dag.vars()[parts[k].step_var[j]].node;
      if (node >= 0 && parts[k].node_step[node] == static_cast<int>(j)) part_steps[k].insert(node);
    }
  std::vector<BodyPrinter> bodies;
  for (size_t f = 0; f < fns.size(); ++f) {
    bodies.emplace_back(fns[f].program, code[f], opt.print, constants, "", fns[f].guard ? &*fns[f].guard : nullptr, fns[f].name,
                        &part_steps);
    shared.trig_read = shared.trig_read || !bodies.back().holders(shared.part_vars).empty();
    for (const auto& [part, node] : bodies.back().reads())
      if (shared.readers[part].empty() || shared.readers[part].back() != fns[f].name) shared.readers[part].push_back(fns[f].name);
  }
  c += shared.definitions(m, r, opt.print, constants);
  bool ldlt_printed = false;
  for (size_t f = 0; f < fns.size(); ++f) {
    if (!fns[f].absent.empty()) continue;
    if (fns[f].body != abi::Body::program && !ldlt_printed) c += ldlt_helpers(m.n), ldlt_printed = true;
    c += fmt::format("\n// {}\n{} {}_{}({}) {{\n", fns[f].name, return_type(fns[f]), r, fns[f].name, fns[f].signature());
    if (fns[f].body == abi::Body::mass_matrix_solve) {
      c += mass_matrix_solve_body(r, m.n) + "}\n";
      continue;
    }
    if (fns[f].body == abi::Body::forward_dynamics_derivatives) {
      c += forward_dynamics_derivatives_body(r, m.n) + "}\n";
      continue;
    }
    bodies[f].name_imported(shared.members, shared.part_vars);
    const std::string code = shared.calls(bodies[f].holders(shared.part_vars)) + bodies[f].print();
    c += unread_inputs(fns[f], code) + code + "}\n";
  }
  c += fmt::format("\nvoid {}_sincos(double x, double* s, double* c) {{\n"
                   "  const double xs[4] = {{x, 0.0, 0.0, 0.0}};  // the path of joint_trig\n"
                   "  double ss[4], cs[4];\n  sincos_angles(xs, ss, cs, 1);\n  *s = ss[0];\n  *c = cs[0];\n}}\n", r);
  c += function_table(m, bp, fns, r);
  c.insert(constants_at, constants_block(used_constants(constants, c.substr(constants_at)),
                                         m.desc.file.substr(m.desc.file.find_last_of('/') + 1)));
  gc.files = {{r + ".h", c_header(head, m, bp, fns, r)}, {r + ".cpp", c}, {r + ".hpp", eigen_layer(head, m, bp, fns, r)}};
  return gc;
}

}  // namespace dynreg::gen
