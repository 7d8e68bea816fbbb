// The exact expression language of robot files (expression.hpp).
#include "expression.hpp"
#include "exact_text.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace dynreg::gen {

// ---------------------------------------------------------------------------------------------
// Exact expression parser (recursive descent).
namespace {

constexpr int max_expression_depth = 100;    // nesting of parentheses, signs and powers
constexpr long max_power_exponent = 64;      // |n| in x^n
constexpr long max_power_bits = 1L << 16;    // size of an exact numeric power, in bits
constexpr double max_trig_argument = 1e6;    // |x| in sin(x), cos(x): beyond, evalf is noise

// Whether d is zero: exactly for numbers, numerically (60 digits, |d| < 1e-45) for other
// constants such as sin(1)^2 + cos(1)^2 - 1, which GiNaC does not simplify.
bool is_zero_constant(const GiNaC::ex& d) {
  if (d.is_zero()) return true;
  if (GiNaC::is_a<GiNaC::numeric>(d)) return false;
  long saved = GiNaC::Digits;
  GiNaC::Digits = 60;
  GiNaC::ex f;
  try {
    f = GiNaC::evalf(d);
  } catch (...) {
    GiNaC::Digits = saved;
    throw;
  }
  GiNaC::Digits = saved;
  if (!GiNaC::is_a<GiNaC::numeric>(f)) return false;
  const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(f);
  return GiNaC::abs(v) < GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(-45));
}

class ExprParser {
 public:
  // advance: pos is the position of the text's first character and errors point at the offending
  // character (otherwise at pos). any_name: unknown identifiers become fresh symbols (syntax check).
  // context: prefix of every message (e.g. "'joint 1.a': ").
  ExprParser(const std::string& t, const std::map<std::string, GiNaC::ex>& names, SourcePos pos, bool advance,
             bool any_name, std::string context, const std::set<std::string>* later = nullptr)
      : t_(t), names_(names), pos_(std::move(pos)), advance_(advance), any_name_(any_name), context_(std::move(context)),
        later_(later) {}

  GiNaC::ex parse() {
    try {
      skip();
      if (i_ >= t_.size()) fail("empty expression");
      GiNaC::ex e = sum();
      skip();
      if (i_ < t_.size()) fail("unexpected " + char_text(t_[i_]));
      return e;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {  // GiNaC (pole_error, overflow, ...) on a valid syntax
      fail(std::string("cannot evaluate (") + e.what() + ")");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    SourcePos p = pos_;
    if (p.column > 0 && advance_) p.column += static_cast<int>(i_);
    throw InputError(p, context_ + what + " in expression " + quote_text(t_));
  }
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  struct Depth {
    ExprParser& p;
    explicit Depth(ExprParser& pp) : p(pp) {
      if (++p.depth_ > max_expression_depth)
        p.fail("expression nested too deeply (more than " + std::to_string(max_expression_depth) + " levels)");
    }
    ~Depth() { --p.depth_; }
  };
  GiNaC::ex sum() {
    GiNaC::ex e = product();
    for (;;) {
      if (eat('+')) e += product();
      else if (eat('-')) e -= product();
      else return e;
    }
  }
  GiNaC::ex product() {
    GiNaC::ex e = unary();
    for (;;) {
      if (eat('*')) {
        e *= unary();
      } else if (eat('/')) {
        size_t at = i_;
        GiNaC::ex d = unary();
        if (is_zero_constant(d)) {
          i_ = at;
          skip();
          fail("division by zero");
        }
        e /= d;
      } else {
        return e;
      }
    }
  }
  GiNaC::ex unary() {
    Depth guard(*this);
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return power();
  }
  GiNaC::ex power() {
    GiNaC::ex b = primary();
    if (eat('^')) {
      size_t at = i_;
      GiNaC::ex e = unary();
      if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_integer()) {
        i_ = at;
        skip();
        fail("only integer powers are supported");
      }
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
      if (GiNaC::abs(n) > max_power_exponent) {
        i_ = at;
        skip();
        fail("exponent " + exact::text(n) + " is too large (at most " + std::to_string(max_power_exponent) + ")");
      }
      if (n.is_zero() && is_zero_constant(b)) fail("0^0 is undefined");
      if (n.is_negative() && is_zero_constant(b)) fail("division by zero (0 to a negative power)");
      if (GiNaC::is_a<GiNaC::numeric>(b) && GiNaC::ex_to<GiNaC::numeric>(b).is_rational()) {
        const GiNaC::numeric& r = GiNaC::ex_to<GiNaC::numeric>(b);
        long bits = r.numer().int_length() + r.denom().int_length();
        if (bits * n.to_long() > max_power_bits || -bits * n.to_long() > max_power_bits)
          fail("power too large (more than " + std::to_string(max_power_bits) + " bits)");
      }
      return GiNaC::pow(b, e);
    }
    return b;
  }
  GiNaC::ex primary() {
    skip();
    if (i_ >= t_.size()) fail("missing operand");
    char c = t_[i_];
    if (c == '(') {
      ++i_;
      GiNaC::ex e = sum();
      if (!eat(')')) fail("missing ')'");
      return e;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t s = i_;
      while (i_ < t_.size() && (std::isalnum(static_cast<unsigned char>(t_[i_])) || t_[i_] == '_')) ++i_;
      std::string id = t_.substr(s, i_ - s);
      if (id == "pi") return GiNaC::Pi;
      if (id == "sqrt" || id == "sin" || id == "cos") {
        if (!eat('(')) fail("'" + id + "' needs '('");
        size_t at = i_;
        GiNaC::ex a = sum();
        if (!eat(')')) fail("missing ')'");
        GiNaC::ex f = GiNaC::evalf(a);
        if (GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_real()) {
          const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(f);
          if (id == "sqrt" && v.is_negative()) {
            i_ = at;
            skip();
            fail("square root of a negative number");
          }
          if (id != "sqrt" && GiNaC::abs(v) > GiNaC::numeric(static_cast<long>(max_trig_argument))) {
            i_ = at;
            skip();
            fail("argument of " + id + " is too large (|x| > 1e6)");
          }
        }
        if (id == "sqrt") return GiNaC::sqrt(a);
        return id == "sin" ? GiNaC::sin(a) : GiNaC::cos(a);
      }
      std::string lower = id;
      std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
      if (lower == "nan" || lower == "inf" || lower == "infinity") {
        i_ = s;
        fail("not a finite number: '" + id + "'");
      }
      auto it = names_.find(id);
      if (it == names_.end()) {
        if (any_name_) return fresh_.emplace(id, GiNaC::symbol(id)).first->second;
        i_ = s;
        if (later_ && later_->count(id))
          fail("constant '" + id + "' is defined further down (a constant can use only the constants above it)");
        std::vector<std::string> cands;
        for (auto& kv : names_) cands.push_back(kv.first);
        cands.push_back("pi");
        std::string near = closest_name(id, cands);
        fail("unknown name '" + id + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      return it->second;
    }
    fail("unexpected " + char_text(c));
  }
  // Decimal literal -> exact rational: 5.0e-4 -> 1/2000.
  GiNaC::ex number() {
    size_t s = i_;
    std::string digits;
    long exp10 = 0;
    bool any = false;
    while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) digits += t_[i_++], any = true;
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) digits += t_[i_++], --exp10, any = true;
    }
    if (!any) {
      i_ = s;
      if (t_.compare(s, 4, ".nan") == 0 || t_.compare(s, 4, ".NaN") == 0 || t_.compare(s, 4, ".NAN") == 0 ||
          t_.compare(s, 4, ".inf") == 0 || t_.compare(s, 4, ".Inf") == 0 || t_.compare(s, 4, ".INF") == 0)
        fail("not a finite number: '" + t_.substr(s, 4) + "'");
      fail("malformed number");
    }
    if (digits.size() > 1000) {
      i_ = s;
      fail("number has more than 1000 digits");
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      int sign = 1;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) sign = t_[i_++] == '-' ? -1 : 1;
      size_t es = i_;
      long e = 0;
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) {
        e = e * 10 + (t_[i_++] - '0');
        if (e > 400) {
          i_ = s;
          fail("exponent out of range");
        }
      }
      if (es == i_) {
        i_ = s;
        fail("malformed exponent");
      }
      exp10 += sign * e;
    }
    // Leading zeros removed: GiNaC reads the digit string as a decimal integer.
    size_t nz = digits.find_first_not_of('0');
    digits = nz == std::string::npos ? "0" : digits.substr(nz);
    GiNaC::numeric v(digits.c_str());
    GiNaC::numeric ten(10);
    v *= GiNaC::pow(ten, GiNaC::numeric(exp10));
    return v;
  }

  const std::string& t_;
  const std::map<std::string, GiNaC::ex>& names_;
  SourcePos pos_;
  bool advance_, any_name_;
  std::string context_;
  const std::set<std::string>* later_;  // constants defined further down (not usable yet)
  std::map<std::string, GiNaC::symbol> fresh_;  // any_name: one symbol per unknown name
  size_t i_ = 0;
  int depth_ = 0;
};

}  // namespace

GiNaC::ex parse_expression_at(const std::string& text, const std::map<std::string, GiNaC::ex>& names,
                              const SourcePos& pos, bool advance, bool any_name, const std::string& context,
                              const std::set<std::string>* later) {
  return ExprParser(text, names, pos, advance, any_name, context, later).parse();
}

GiNaC::ex parse_expression(const std::string& text, const std::map<std::string, GiNaC::ex>& names,
                           const SourcePos& pos) {
  return parse_expression_at(text, names, pos, true, false);
}

}  // namespace dynreg::gen
