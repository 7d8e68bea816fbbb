// Stage 1: parse. YAML robot description -> RobotDescription (exact numbers, checked fields).
#include "parse.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace dynreg::gen {

std::string SourcePos::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (column > 0) s += ":" + std::to_string(column);
  return s;
}

InputError::InputError(const SourcePos& pos, const std::string& what)
    : std::runtime_error(pos.str() + ": " + what) {}

// ---------------------------------------------------------------------------------------------
// Exact expression parser (recursive descent).
namespace {

class ExprParser {
 public:
  ExprParser(const std::string& t, const std::map<std::string, GiNaC::ex>& names, SourcePos pos)
      : t_(t), names_(names), pos_(std::move(pos)) {}

  GiNaC::ex parse() {
    skip();
    if (i_ >= t_.size()) fail("empty expression");
    GiNaC::ex e = sum();
    skip();
    if (i_ < t_.size()) fail(std::string("unexpected '") + t_[i_] + "'");
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    SourcePos p = pos_;
    if (p.column > 0) p.column += static_cast<int>(i_);
    throw InputError(p, what + " in expression '" + t_ + "'");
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
        GiNaC::ex d = unary();
        if (d.is_zero()) fail("division by zero");
        e /= d;
      } else {
        return e;
      }
    }
  }
  GiNaC::ex unary() {
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return power();
  }
  GiNaC::ex power() {
    GiNaC::ex b = primary();
    if (eat('^')) {
      GiNaC::ex e = unary();
      if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_integer())
        fail("only integer powers are supported");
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
        GiNaC::ex a = sum();
        if (!eat(')')) fail("missing ')'");
        if (id == "sqrt") {
          if (GiNaC::is_a<GiNaC::numeric>(a) && GiNaC::ex_to<GiNaC::numeric>(a).is_negative())
            fail("square root of a negative number");
          return GiNaC::sqrt(a);
        }
        return id == "sin" ? GiNaC::sin(a) : GiNaC::cos(a);
      }
      auto it = names_.find(id);
      if (it == names_.end()) {
        std::string lower = id;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        i_ = s;
        if (lower == "nan" || lower == "inf" || lower == "infinity") fail("not a finite number: '" + id + "'");
        std::vector<std::string> cands;
        for (auto& kv : names_) cands.push_back(kv.first);
        cands.push_back("pi");
        std::string near = closest_name(id, cands);
        fail("unknown name '" + id + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      return it->second;
    }
    fail(std::string("unexpected '") + c + "'");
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
      fail("malformed number");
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
    GiNaC::numeric v(digits.c_str());
    GiNaC::numeric ten(10);
    v *= GiNaC::pow(ten, GiNaC::numeric(exp10));
    return v;
  }

  const std::string& t_;
  const std::map<std::string, GiNaC::ex>& names_;
  SourcePos pos_;
  size_t i_ = 0;
};

}  // namespace

GiNaC::ex parse_expression(const std::string& text, const std::map<std::string, GiNaC::ex>& names,
                           const SourcePos& pos) {
  return ExprParser(text, names, pos).parse();
}

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  auto dist = [](const std::string& a, const std::string& b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
      }
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  size_t bestd = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    size_t d = dist(word, c);
    if (d < bestd) bestd = d, best = c;
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// SHA-256 (FIPS 180-4), so generated headers name their input by a hash users can check with
// sha256sum.
std::string sha256_hex(const std::string& bytes) {
  static const uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
      0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
      0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
      0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
      0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
      0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string m = bytes;
  uint64_t bitlen = static_cast<uint64_t>(bytes.size()) * 8;
  m += static_cast<char>(0x80);
  while (m.size() % 64 != 56) m += '\0';
  for (int i = 7; i >= 0; --i) m += static_cast<char>((bitlen >> (8 * i)) & 0xff);
  auto rotr = [](uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (size_t off = 0; off < m.size(); off += 64) {
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = (uint32_t(uint8_t(m[off + 4 * i])) << 24) | (uint32_t(uint8_t(m[off + 4 * i + 1])) << 16) |
             (uint32_t(uint8_t(m[off + 4 * i + 2])) << 8) | uint32_t(uint8_t(m[off + 4 * i + 3]));
    for (int i = 16; i < 64; ++i) {
      uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      uint32_t S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
      uint32_t ch = (e & f) ^ (~e & g);
      uint32_t t1 = hh + S1 + ch + k[i] + w[i];
      uint32_t S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
      uint32_t mj = (a & b) ^ (a & c) ^ (b & c);
      uint32_t t2 = S0 + mj;
      hh = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
    }
    h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += hh;
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (uint32_t v : h)
    for (int i = 7; i >= 0; --i) out += hex[(v >> (4 * i)) & 0xf];
  return out;
}

// ---------------------------------------------------------------------------------------------
// The YAML reader.
namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  SourcePos at(const YAML::Node& n) const {
    auto m = n.Mark();
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const { throw InputError(at(n), what); }

  // Checks a map's keys against the allowed ones: unknown keys ("did you mean"), duplicates and
  // missing required keys are errors.
  void check_keys(const YAML::Node& map, const std::string& what, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional) const {
    if (!map.IsMap()) fail(map, what + " must be a mapping");
    std::vector<std::string> all = required;
    all.insert(all.end(), optional.begin(), optional.end());
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) fail(it->first, "keys of " + what + " must be plain names");
      std::string key = it->first.Scalar();
      if (std::find(all.begin(), all.end(), key) == all.end()) {
        std::string near = closest_name(key, all);
        fail(it->first, "unknown key '" + key + "' in " + what + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      if (!seen.insert(key).second) fail(it->first, "duplicate key '" + key + "' in " + what);
    }
    for (const auto& r : required)
      if (!seen.count(r)) fail(map, what + " is missing the required key '" + r + "'");
  }

  std::string scalar(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, "'" + field + "' must be a scalar");
    return n.Scalar();
  }

  // A number or an exact expression, over the constants defined so far.
  GiNaC::ex value(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, "'" + field + "' must be a number or an expression");
    std::string text = n.Scalar();
    if (text.empty()) fail(n, "'" + field + "' is empty");
    GiNaC::ex v = parse_expression(text, names, at(n));
    if (!is_constant(v)) fail(n, "'" + field + "' is not a constant");
    return v;
  }
  GiNaC::ex positive(const YAML::Node& n, const std::string& field) const {
    GiNaC::ex v = value(n, field);
    if (!(GiNaC::evalf(v) > 0)) fail(n, "'" + field + "' must be positive, got " + n.Scalar());
    return v;
  }
  GiNaC::ex nonnegative(const YAML::Node& n, const std::string& field) const {
    GiNaC::ex v = value(n, field);
    if (GiNaC::evalf(v) < 0) fail(n, "'" + field + "' must not be negative, got " + n.Scalar());
    return v;
  }
  static bool is_constant(const GiNaC::ex& v) {
    GiNaC::ex f = GiNaC::evalf(v);
    return GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_real();
  }
  std::vector<GiNaC::ex> vector(const YAML::Node& n, const std::string& field, size_t len) const {
    if (!n.IsSequence()) fail(n, "'" + field + "' must be a list of " + std::to_string(len) + " numbers");
    if (n.size() != len)
      fail(n, "'" + field + "' must have " + std::to_string(len) + " elements, got " + std::to_string(n.size()));
    std::vector<GiNaC::ex> v;
    for (size_t i = 0; i < len; ++i) v.push_back(value(n[i], field + "[" + std::to_string(i) + "]"));
    return v;
  }

  std::map<std::string, GiNaC::ex> names;  // constants usable in expressions
  std::string file_;
};

bool valid_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

RobotDescription parse_robot_text(const std::string& text, const std::string& file) {
  RobotDescription rd;
  rd.file = file;
  rd.file_sha256 = sha256_hex(text);
  Reader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError({file, 1, 1}, "a robot file must be a YAML mapping");
  r.check_keys(root, "the robot file", {"name", "joints"},
               {"convention", "inertial_reference", "gravity", "constants", "base_parameters", "description"});

  rd.name = r.scalar(root["name"], "name");
  if (!valid_identifier(rd.name)) r.fail(root["name"], "'name' must be a C identifier (letters, digits, _), got '" + rd.name + "'");

  if (root["convention"]) {
    std::string c = r.scalar(root["convention"], "convention");
    if (c == "standard_dh") rd.convention = Convention::standard_dh;
    else if (c == "modified_dh") rd.convention = Convention::modified_dh;
    else {
      std::string near = closest_name(c, {"standard_dh", "modified_dh"});
      r.fail(root["convention"], "unknown convention '" + c + "'" + (near.empty() ? " (standard_dh or modified_dh)" : " (did you mean '" + near + "'?)"));
    }
  }
  if (root["inertial_reference"]) {
    std::string c = r.scalar(root["inertial_reference"], "inertial_reference");
    if (c == "own_frame") rd.reference = InertialReference::own_frame;
    else if (c == "previous_frame") rd.reference = InertialReference::previous_frame;
    else {
      std::string near = closest_name(c, {"own_frame", "previous_frame"});
      r.fail(root["inertial_reference"], "unknown inertial_reference '" + c + "'" + (near.empty() ? " (own_frame or previous_frame)" : " (did you mean '" + near + "'?)"));
    }
  }

  if (root["constants"]) {
    const YAML::Node& cs = root["constants"];
    if (!cs.IsMap()) r.fail(cs, "'constants' must be a mapping of name: value");
    std::set<std::string> seen;
    for (auto it = cs.begin(); it != cs.end(); ++it) {
      std::string nm = r.scalar(it->first, "constants");
      if (!valid_identifier(nm)) r.fail(it->first, "constant name '" + nm + "' is not an identifier");
      if (nm == "pi" || nm == "sqrt" || nm == "sin" || nm == "cos") r.fail(it->first, "constant name '" + nm + "' is reserved");
      if (!seen.insert(nm).second) r.fail(it->first, "duplicate constant '" + nm + "'");
      GiNaC::ex v = r.value(it->second, "constants." + nm);
      rd.constants.emplace_back(nm, v);
      r.names[nm] = v;
    }
  }

  if (root["gravity"]) {
    auto g = r.vector(root["gravity"], "gravity", 3);
    for (int i = 0; i < 3; ++i) rd.gravity[i] = g[i];
  } else {
    rd.gravity[0] = 0, rd.gravity[1] = 0, rd.gravity[2] = GiNaC::numeric(-981, 100);
  }

  const YAML::Node& js = root["joints"];
  if (!js.IsSequence()) r.fail(js, "'joints' must be a list");
  if (js.size() == 0) r.fail(js, "'joints' is empty: a robot needs at least one joint");
  if (js.size() > static_cast<size_t>(max_joints))
    r.fail(js, "'joints' has " + std::to_string(js.size()) + " joints; dynreg supports at most " + std::to_string(max_joints));
  std::set<std::string> joint_names;
  for (size_t i = 0; i < js.size(); ++i) {
    const YAML::Node& j = js[i];
    std::string where = "joint " + std::to_string(i + 1);
    r.check_keys(j, where, {"type", "a", "alpha", "d", "theta"}, {"name", "rotor", "inertial", "friction"});
    JointDesc jd;
    jd.pos = r.at(j);
    jd.name = j["name"] ? r.scalar(j["name"], where + ".name") : "q" + std::to_string(i + 1);
    if (!valid_identifier(jd.name)) r.fail(j["name"], "joint name '" + jd.name + "' is not an identifier");
    if (!joint_names.insert(jd.name).second) r.fail(j["name"], "duplicate joint name '" + jd.name + "'");
    std::string type = r.scalar(j["type"], where + ".type");
    if (type == "revolute") jd.type = JointType::revolute;
    else if (type == "prismatic") jd.type = JointType::prismatic;
    else {
      std::string near = closest_name(type, {"revolute", "prismatic"});
      r.fail(j["type"], "unknown joint type '" + type + "'" + (near.empty() ? " (revolute or prismatic)" : " (did you mean '" + near + "'?)"));
    }
    jd.a = r.value(j["a"], where + ".a");
    jd.alpha = r.value(j["alpha"], where + ".alpha");
    jd.d = r.value(j["d"], where + ".d");
    jd.theta = r.value(j["theta"], where + ".theta");
    if (j["rotor"]) {
      const YAML::Node& rt = j["rotor"];
      r.check_keys(rt, where + ".rotor", {"gear_ratio"}, {"inertia"});
      RotorDesc rdsc;
      rdsc.pos = r.at(rt);
      GiNaC::ex kr = r.value(rt["gear_ratio"], where + ".rotor.gear_ratio");
      if (!(GiNaC::evalf(kr) > 0)) r.fail(rt["gear_ratio"], where + ".rotor.gear_ratio must be positive, got " + rt["gear_ratio"].Scalar());
      rdsc.gear_ratio = kr;
      if (rt["inertia"]) rdsc.inertia = r.positive(rt["inertia"], where + ".rotor.inertia");
      jd.rotor = rdsc;
    }
    if (j["inertial"]) {
      const YAML::Node& in = j["inertial"];
      r.check_keys(in, where + ".inertial", {"mass", "com", "inertia"}, {});
      InertialData d;
      d.mass = r.nonnegative(in["mass"], where + ".inertial.mass");
      auto com = r.vector(in["com"], where + ".inertial.com", 3);
      auto I = r.vector(in["inertia"], where + ".inertial.inertia", 6);
      for (int k = 0; k < 3; ++k) d.com[k] = com[k];
      for (int k = 0; k < 6; ++k) d.inertia[k] = I[k];
      // Physical consistency of the inertia about the centre of mass: positive definite and the
      // triangle inequalities of the principal moments (checked on the diagonal form).
      double xx = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[0])).to_double();
      double yy = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[1])).to_double();
      double zz = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[2])).to_double();
      double xy = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[3])).to_double();
      double xz = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[4])).to_double();
      double yz = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(I[5])).to_double();
      double m1 = xx, m2 = xx * yy - xy * xy, m3 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * xz) + xz * (xy * yz - yy * xz);
      // A massless placeholder link may carry a rotational inertia only about some axes.
      bool psd = m1 >= 0 && m2 >= 0 && m3 >= 0 && yy >= 0 && zz >= 0;
      if (!psd) r.fail(in["inertia"], where + ".inertial.inertia is not positive semidefinite");
      if (!(xx + yy >= zz && yy + zz >= xx && xx + zz >= yy))
        rd.warnings.push_back(r.at(in["inertia"]).str() + ": warning: " + where +
                              ".inertial.inertia violates the triangle inequality of moments of inertia (kept as given)");
      jd.inertial = d;
    }
    if (j["friction"]) {
      const YAML::Node& fr = j["friction"];
      r.check_keys(fr, where + ".friction", {}, {"viscous", "coulomb"});
      if (fr.size() == 0) r.fail(fr, where + ".friction is empty (give viscous and/or coulomb)");
      if (fr["viscous"]) jd.viscous = r.nonnegative(fr["viscous"], where + ".friction.viscous");
      if (fr["coulomb"]) jd.coulomb = r.nonnegative(fr["coulomb"], where + ".friction.coulomb");
    }
    rd.joints.push_back(std::move(jd));
  }

  if (root["base_parameters"]) {
    const YAML::Node& bp = root["base_parameters"];
    rd.declared_base_pos = r.at(bp);
    if (!bp.IsSequence()) r.fail(bp, "'base_parameters' must be a list of 'name: expression' entries");
    std::set<std::string> seen;
    for (size_t i = 0; i < bp.size(); ++i) {
      const YAML::Node& e = bp[i];
      if (!e.IsMap() || e.size() != 1) r.fail(e, "base_parameters entry " + std::to_string(i + 1) + " must be one 'name: expression'");
      auto it = e.begin();
      DeclaredBaseParameter d;
      d.name = r.scalar(it->first, "base_parameters");
      if (!valid_identifier(d.name)) r.fail(it->first, "base parameter name '" + d.name + "' is not an identifier");
      if (!seen.insert(d.name).second) r.fail(it->first, "duplicate base parameter '" + d.name + "'");
      d.text = r.scalar(it->second, "base_parameters." + d.name);
      d.pos = r.at(it->second);
      rd.declared_base.push_back(d);
    }
    if (rd.declared_base.empty()) r.fail(bp, "'base_parameters' is empty (omit it for automatic base parameters)");
  }
  return rd;
}

RobotDescription parse_robot_file(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError({path, 0, 0}, "cannot open robot file");
  if (!S_ISREG(st.st_mode)) throw InputError({path, 0, 0}, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open robot file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_robot_text(ss.str(), path);
}

}  // namespace dynreg::gen
