// Stage 1, URDF: a URDF file -> RobotDescription in general joint frames (convention general).
//
// The XML is read with tinyxml2 (Debian libtinyxml2-dev), with dynreg's own URDF semantics here:
// urdfdom's parser reports neither the line of a fault nor, for most faults, the element, and
// every message of dynreg names file, line and element. tinyxml2 gives the line of every element
// (XMLElement::GetLineNum) and of a syntax error.
//
// Semantics. The URDF is a tree of links joined by joints. The robot is the serial chain from the
// base link (default: the root) to the tip link (default: the child of the last movable joint,
// when only one chain has one). Frame 0 is the base link's frame, frame j the child link of the
// j-th movable joint of the chain. Everything else is rigidly attached to one of those frames and
// merged into its body exactly (mass, first moment and inertia added about the frame origin):
// links behind fixed joints, and links behind movable joints off the chain or beyond the tip,
// which are locked at zero (with a warning listing those joints). Bodies on the base do not move
// and do not count.
#include "exact_text.hpp"
#include "parse.hpp"
#include "physical_checks.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace dynreg::gen {

namespace {

using GiNaC::ex;
using tinyxml2::XMLElement;

struct UrdfInertial {
  ex mass;
  Frame origin;                // the centre of mass and the axes of `inertia`, in the link frame
  std::vector<ex> inertia;     // Ixx, Iyy, Izz, Ixy, Ixz, Iyz about the centre of mass
};

struct UrdfLink {
  std::string name;
  const XMLElement* element = nullptr;
  std::optional<UrdfInertial> inertial;
  int parent_joint = -1;
  std::vector<int> child_joints;
};

struct UrdfJoint {
  std::string name, type;
  const XMLElement* element = nullptr;
  int parent = -1, child = -1;  // link indices
  Frame origin;
  std::array<ex, 3> rpy{0, 0, 0};
  V3 axis{1, 0, 0};
  const XMLElement* axis_element = nullptr;
  const XMLElement* mimic = nullptr;
  std::optional<JointLimits> limits;
  bool movable() const { return type != "fixed"; }
};

bool is_identity(const M3& R) {
  const M3 I = identity_frame().R;
  for (int e = 0; e < 9; ++e)
    if (!(R[e] - I[e]).is_zero()) return false;
  return true;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A URDF name as a C identifier: other characters become '_'.
std::string identifier(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
  return s;
}

class UrdfReader {
 public:
  UrdfReader(const std::string& file, RobotDescription& rd) : file_(file), rd_(rd) {}

  SourcePos at(const XMLElement* e) const { return {file_, e ? e->GetLineNum() : 0, 0}; }
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const { throw InputError(at(e), what); }

  // "<joint name='elbow'>" for messages.
  static std::string describe(const XMLElement* e) {
    const char* nm = e->Attribute("name");
    return std::string("<") + e->Name() + (nm ? std::string(" name='") + nm + "'" : "") + ">";
  }

  std::string required_attribute(const XMLElement* e, const char* attr, const std::string& where) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, where + ": <" + e->Name() + "> has no '" + attr + "' attribute");
    return v;
  }

  // The numbers of an attribute, exactly (decimals -> rationals): `count` of them, or the
  // defaults when the attribute is absent and defaults are given.
  std::vector<ex> numbers(const XMLElement* e, const char* attr, size_t count, const std::string& where,
                          const std::vector<ex>& defaults = {}) const {
    const char* v = e->Attribute(attr);
    if (!v) {
      if (defaults.empty()) fail(e, where + ": <" + e->Name() + "> has no '" + attr + "' attribute");
      return defaults;
    }
    std::vector<std::string> tokens;
    std::string t;
    for (const char* c = v;; ++c) {
      if (*c == 0 || std::isspace(static_cast<unsigned char>(*c))) {
        if (!t.empty()) tokens.push_back(t), t.clear();
        if (*c == 0) break;
      } else {
        t += *c;
      }
    }
    const std::string field = where + ": <" + e->Name() + " " + attr + "=\"" + v + "\">";
    if (tokens.size() != count)
      fail(e, field + " must have " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                  std::to_string(tokens.size()));
    std::vector<ex> out;
    for (const auto& tok : tokens) {
      const std::string l = lower(tok);
      const std::string bare = !l.empty() && (l[0] == '-' || l[0] == '+') ? l.substr(1) : l;
      if (bare == "nan" || bare == "inf" || bare == "infinity")
        fail(e, field + ": '" + tok + "' is not a finite number");
      // A decimal number (URDF's xs:double), read exactly by the expression language's number
      // syntax; no names, operators or fractions.
      if (tok.find_first_not_of("0123456789+-.eE") != std::string::npos) fail(e, field + ": '" + tok + "' is not a number");
      ex x;
      try {
        x = parse_expression(tok, {}, at(e));
      } catch (const InputError&) {
        fail(e, field + ": '" + tok + "' is not a number");
      }
      if (!GiNaC::is_a<GiNaC::numeric>(x) || !GiNaC::ex_to<GiNaC::numeric>(x).is_rational())
        fail(e, field + ": '" + tok + "' is not a number");
      const GiNaC::numeric a = GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x));
      if (a > GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(100)) ||
          (!a.is_zero() && a < GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(-100))))
        fail(e, field + ": '" + tok + "' is out of range (|value| > 1e100 or 0 < |value| < 1e-100)");
      out.push_back(x);
    }
    return out;
  }

  void snap(const XMLElement* e, const std::string& what) {
    rd_.snaps.push_back(at(e).str() + ": " + what);
    rd_.warnings.push_back(at(e).str() + ": warning: " + what);
  }

  // <origin xyz rpy> under `parent` (identity when absent); angles within 1e-9 of a multiple of
  // pi/2 snapped and reported.
  Frame origin(const XMLElement* parent, const std::string& where, std::array<ex, 3>* rpy_out) {
    const XMLElement* o = parent->FirstChildElement("origin");
    Frame f = identity_frame();
    std::array<ex, 3> rpy{0, 0, 0};
    if (o) {
      const auto xyz = numbers(o, "xyz", 3, where, {0, 0, 0});
      const auto a = numbers(o, "rpy", 3, where, {0, 0, 0});
      for (int k = 0; k < 3; ++k) {
        f.p[k] = xyz[k];
        bool snapped = false;
        rpy[k] = snap_angle(a[k], snapped);
        if (snapped)
          snap(o, where + ": <origin rpy> " + "rpy"[k] + std::string(" = ") + exact_text(a[k]) + " taken as " + exact_text(rpy[k]) +
                      " exactly");
      }
      f.R = rotation_rpy(rpy[0], rpy[1], rpy[2]);
    }
    if (rpy_out) *rpy_out = rpy;
    return f;
  }

  UrdfInertial inertial(const XMLElement* e, const std::string& where) {
    UrdfInertial in;
    in.origin = origin(e, where, nullptr);
    const XMLElement* m = e->FirstChildElement("mass");
    if (!m) fail(e, where + ": <inertial> has no <mass>");
    in.mass = numbers(m, "value", 1, where)[0];
    if (GiNaC::ex_to<GiNaC::numeric>(in.mass).is_negative())
      fail(m, where + ": <mass value=\"" + exact_text(in.mass) + "\"> must not be negative");
    const XMLElement* i = e->FirstChildElement("inertia");
    if (!i) fail(e, where + ": <inertial> has no <inertia>");
    auto one = [&](const char* a) { return numbers(i, a, 1, where)[0]; };
    in.inertia = {one("ixx"), one("iyy"), one("izz"), one("ixy"), one("ixz"), one("iyz")};
    if (!inertia_psd(in.inertia))
      fail(i, where + ": <inertia> is not physical: the tensor (ixx ixy ixz; ixy iyy iyz; ixz iyz izz) is not positive "
                      "semidefinite");
    if (!inertia_triangle_inequality(in.inertia))
      rd_.warnings.push_back(at(i).str() + ": warning: " + where +
                             ": <inertia> violates the triangle inequality of moments of inertia (kept as given)");
    return in;
  }

  // <axis xyz> (default 1 0 0): components snapped to 0, +-1 within 1e-12, then exactly unit.
  V3 axis(const XMLElement* j, const std::string& where) {
    const XMLElement* a = j->FirstChildElement("axis");
    if (!a) return {1, 0, 0};
    const auto v = numbers(a, "xyz", 3, where, {1, 0, 0});
    V3 s;
    for (int k = 0; k < 3; ++k) {
      bool snapped = false;
      s[k] = snap_axis_component(v[k], snapped);
      if (snapped)
        snap(a, where + ": <axis xyz> component " + std::to_string(k + 1) + " = " + exact_text(v[k]) + " taken as " +
                    exact_text(s[k]) + " exactly");
    }
    if (s[0].is_zero() && s[1].is_zero() && s[2].is_zero()) fail(a, where + ": <axis xyz=\"" + std::string(a->Attribute("xyz")) + "\"> is zero; the axis must be a unit vector");
    V3 unit;
    if (!exact_unit_axis(s, unit))
      fail(a, where + ": <axis xyz=\"" + std::string(a->Attribute("xyz")) + "\"> is not a unit vector (length " +
                  fmt_double(std::sqrt(exact::to_double(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))) + ")");
    return unit;
  }

  static std::string fmt_double(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
  }

  // <limit lower upper effort velocity>: position limits when lower < upper (revolute and
  // prismatic only), velocity and effort when positive (0 means "not given" in many URDFs).
  std::optional<JointLimits> limits(const XMLElement* j, const std::string& type, const std::string& where) {
    const XMLElement* l = j->FirstChildElement("limit");
    if (!l) return std::nullopt;
    JointLimits lim;
    auto optional_number = [&](const char* a) -> std::optional<double> {
      if (!l->Attribute(a)) return std::nullopt;
      return exact::to_double(numbers(l, a, 1, where)[0]);
    };
    const auto lo = optional_number("lower"), hi = optional_number("upper");
    const auto vel = optional_number("velocity"), eff = optional_number("effort");
    if (type != "continuous" && (lo || hi)) {
      const double a = lo.value_or(0), b = hi.value_or(0);
      if (!(a < b)) {
        if (a > b) fail(l, where + ": <limit lower=\"" + fmt_double(a) + "\" upper=\"" + fmt_double(b) + "\">: lower is above upper");
      } else {
        lim.position_min = a, lim.position_max = b;
      }
    }
    for (auto [v, name] : {std::pair{vel, "velocity"}, std::pair{eff, "effort"}})
      if (v && *v < 0) fail(l, where + ": <limit " + name + "=\"" + fmt_double(*v) + "\"> must not be negative");
    if (vel && *vel > 0) lim.velocity = *vel;
    if (eff && *eff > 0) lim.effort = *eff;
    if (!lim.position_min && !lim.velocity && !lim.effort) return std::nullopt;
    return lim;
  }

  // tinyxml2's error in words, with the element it names.
  std::string xml_error_text() const {
    const std::string detail = doc_.ErrorStr(), tag = "XMLElement name=";
    const size_t at = detail.find(tag);
    const std::string element = at == std::string::npos ? "" : "<" + detail.substr(at + tag.size()) + ">";
    using tinyxml2::XMLError;
    switch (doc_.ErrorID()) {
      case XMLError::XML_ERROR_EMPTY_DOCUMENT: return "the file has no XML element";
      case XMLError::XML_ERROR_MISMATCHED_ELEMENT: return "element " + element + " is not closed (its closing tag does not match)";
      case XMLError::XML_ERROR_PARSING_ATTRIBUTE: return "malformed attribute in " + element + " (a missing quote?)";
      case XMLError::XML_ERROR_PARSING_ELEMENT: return "malformed element " + element;
      case XMLError::XML_ERROR_PARSING_COMMENT: return "unterminated comment";
      case XMLError::XML_ERROR_PARSING: return "an element is not closed before the end of the file";
      default: return std::string(doc_.ErrorName()) + (element.empty() ? "" : " in " + element);
    }
  }

  void read(const std::string& text) {
    doc_.Parse(text.c_str(), text.size());
    if (doc_.Error()) throw InputError({file_, doc_.ErrorLineNum(), 0}, "malformed XML: " + xml_error_text());
    const XMLElement* robot = doc_.RootElement();
    if (!robot) throw InputError({file_, 1, 0}, "no XML element: a URDF file has one <robot> element");
    if (std::string(robot->Name()) != "robot")
      fail(robot, "the root element is <" + std::string(robot->Name()) + ">; a URDF file has one <robot> element");
    robot_ = robot;
    for (const XMLElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      UrdfLink l;
      l.element = e;
      l.name = required_attribute(e, "name", "<link>");
      if (link_index_.count(l.name)) fail(e, "link '" + l.name + "' is defined twice (also line " + std::to_string(links_[link_index_[l.name]].element->GetLineNum()) + ")");
      const std::string where = "link '" + l.name + "'";
      if (const XMLElement* in = e->FirstChildElement("inertial")) l.inertial = inertial(in, where);
      link_index_[l.name] = static_cast<int>(links_.size());
      links_.push_back(std::move(l));
    }
    if (links_.empty()) fail(robot, "<robot> has no <link>");
    std::vector<std::string> link_names;
    for (const auto& l : links_) link_names.push_back(l.name);
    std::set<std::string> joint_names;
    for (const XMLElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      UrdfJoint j;
      j.element = e;
      j.name = required_attribute(e, "name", "<joint>");
      const std::string where = "joint '" + j.name + "'";
      if (!joint_names.insert(j.name).second) fail(e, where + " is defined twice");
      j.type = required_attribute(e, "type", where);
      static const std::vector<std::string> types{"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
      if (std::find(types.begin(), types.end(), j.type) == types.end()) {
        std::string near = closest_name(j.type, types);
        fail(e, where + ": unknown joint type '" + j.type + "'" +
                    (near.empty() ? " (revolute, continuous, prismatic, fixed, floating or planar)" : " (did you mean '" + near + "'?)"));
      }
      auto link_of = [&](const char* tag) {
        const XMLElement* x = e->FirstChildElement(tag);
        if (!x) fail(e, where + " has no <" + std::string(tag) + ">");
        const std::string nm = required_attribute(x, "link", where);
        auto it = link_index_.find(nm);
        if (it == link_index_.end()) {
          std::string near = closest_name(nm, link_names);
          fail(x, where + ": <" + std::string(tag) + " link=\"" + nm + "\">: no link '" + nm + "' in the file" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        }
        return it->second;
      };
      j.parent = link_of("parent");
      j.child = link_of("child");
      if (j.parent == j.child) fail(e, where + " joins link '" + links_[j.child].name + "' to itself");
      UrdfLink& child = links_[j.child];
      if (child.parent_joint >= 0)
        fail(e, where + ": link '" + child.name + "' is already the child of joint '" + joints_[child.parent_joint].name +
                    "' (line " + std::to_string(joints_[child.parent_joint].element->GetLineNum()) +
                    "); a link has one parent in a URDF tree");
      j.origin = origin(e, where, &j.rpy);
      if (j.type == "revolute" || j.type == "continuous" || j.type == "prismatic") {
        j.axis = axis(e, where);
        j.limits = limits(e, j.type, where);
      }
      j.mimic = e->FirstChildElement("mimic");
      child.parent_joint = static_cast<int>(joints_.size());
      links_[j.parent].child_joints.push_back(static_cast<int>(joints_.size()));
      joints_.push_back(std::move(j));
    }
    check_tree();
  }

  // One root, no cycles.
  void check_tree() const {
    for (size_t i = 0; i < links_.size(); ++i) {
      std::vector<int> path{static_cast<int>(i)};
      for (int l = static_cast<int>(i); links_[l].parent_joint >= 0;) {
        l = joints_[links_[l].parent_joint].parent;
        auto seen = std::find(path.begin(), path.end(), l);
        if (seen != path.end()) {
          std::string cycle;
          for (auto it = seen; it != path.end(); ++it) cycle = " -> '" + links_[*it].name + "'" + cycle;
          cycle = "'" + links_[l].name + "'" + cycle;
          fail(joints_[links_[l].parent_joint].element,
               "the joints form a cycle (" + cycle + "); a URDF must be a tree");
        }
        path.push_back(l);
      }
    }
    std::vector<int> roots;
    for (size_t i = 0; i < links_.size(); ++i)
      if (links_[i].parent_joint < 0) roots.push_back(static_cast<int>(i));
    if (roots.size() > 1) {
      std::string list;
      for (int r : roots) list += (list.empty() ? "'" : ", '") + links_[r].name + "' (line " + std::to_string(links_[r].element->GetLineNum()) + ")";
      fail(robot_, "several root links: " + list + "; a URDF must be one tree (join them with joints)");
    }
  }

  int find_link(const std::string& name, const char* option) const {
    auto it = link_index_.find(name);
    if (it != link_index_.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& l : links_) names.push_back(l.name);
    std::string near = closest_name(name, names);
    throw InputError({file_, 0, 0}, std::string(option) + " " + name + ": no link '" + name + "' in the file" +
                                        (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }

  // Links below `l` (itself included), depth first in file order.
  void subtree(int l, std::vector<int>& out) const {
    out.push_back(l);
    for (int j : links_[l].child_joints) subtree(joints_[j].child, out);
  }
  bool below(int l, int base) const {
    for (;;) {
      if (l == base) return true;
      if (links_[l].parent_joint < 0) return false;
      l = joints_[links_[l].parent_joint].parent;
    }
  }

  int default_tip(int base) const {
    std::vector<int> all, candidates;
    subtree(base, all);
    for (int l : all) {
      if (l == base || !joints_[links_[l].parent_joint].movable()) continue;
      std::vector<int> sub;
      subtree(l, sub);
      bool last = std::none_of(sub.begin() + 1, sub.end(), [&](int s) { return joints_[links_[s].parent_joint].movable(); });
      if (last) candidates.push_back(l);
    }
    if (candidates.empty())
      throw InputError(at(links_[base].element), "no movable joint below link '" + links_[base].name + "': the robot has no degree of freedom");
    if (candidates.size() > 1) {
      std::string list;
      for (int c : candidates) list += (list.empty() ? "'" : ", '") + links_[c].name + "'";
      throw InputError(at(links_[base].element), "several chains start at link '" + links_[base].name + "' (their last links: " + list +
                                                     "); pick one with --tip LINK");
    }
    return candidates[0];
  }

  // The description of the chain `sel` picks (base and tip links, defaults: the root, the one
  // chain below it): its joints, then each body with what is rigidly attached to it.
  void build(const ChainSelection& sel) {
    const Chain c = select_chain(sel);
    lump_bodies(c);
    rd_.chain_base = links_[c.base].name;
    rd_.chain_tip = links_[c.tip].name;
  }

  const XMLElement* robot() const { return robot_; }

 private:
  struct Chain {
    int base = 0, tip = 0;
    std::map<int, int> dof_of;  // joint index -> 1-based degree of freedom
  };

  // The links and movable joints from base to tip, every joint of it one dynreg can model.
  Chain select_chain(const ChainSelection& sel) const {
    int root = 0;
    while (links_[root].parent_joint >= 0) root = joints_[links_[root].parent_joint].parent;
    const int base = sel.base.empty() ? root : find_link(sel.base, "--base");
    const int tip = sel.tip.empty() ? default_tip(base) : find_link(sel.tip, "--tip");
    if (!below(tip, base))
      throw InputError(at(links_[tip].element), "--tip " + links_[tip].name + ": link '" + links_[tip].name + "' is not below the base link '" +
                                                    links_[base].name + "'");
    // The chain's joints, base to tip.
    std::vector<int> chain;
    for (int l = tip; l != base; l = joints_[links_[l].parent_joint].parent) chain.push_back(links_[l].parent_joint);
    std::reverse(chain.begin(), chain.end());
    Chain c{base, tip, {}};
    std::map<int, int>& dof_of = c.dof_of;
    for (int j : chain) {
      const UrdfJoint& J = joints_[j];
      const std::string where = "joint '" + J.name + "'";
      if (J.type == "floating")
        fail(J.element, where + " is floating: a free-flying body has six degrees of freedom without a joint axis, and dynreg "
                               "models fixed-base serial chains (start the chain below it with --base)");
      if (J.type == "planar")
        fail(J.element, where + " is planar: it has two translations and a rotation with no single axis, and dynreg's joints "
                               "are revolute or prismatic (split it into three joints)");
      if (J.mimic)
        fail(J.mimic, where + " mimics joint '" + std::string(J.mimic->Attribute("joint") ? J.mimic->Attribute("joint") : "?") +
                          "': a coupled joint is not an independent degree of freedom, and every joint of the chain must be one "
                          "(remove <mimic> or end the chain before it)");
      if (J.movable()) dof_of[j] = static_cast<int>(dof_of.size()) + 1;
    }
    const int n = static_cast<int>(dof_of.size());
    if (n == 0)
      throw InputError(at(links_[tip].element), "no movable joint between link '" + links_[base].name + "' and link '" + links_[tip].name + "'");
    if (n > max_joints)
      throw InputError(at(links_[tip].element), "the chain from '" + links_[base].name + "' to '" + links_[tip].name + "' has " +
                                                    std::to_string(n) + " movable joints; dynreg supports at most " + std::to_string(max_joints));
    return c;
  }

  // Every link below the base lumped onto the chain's body it is rigidly attached to (0 = the
  // base): the joints' frames and axes, the bodies' inertia, the warnings for what is locked or
  // ignored, the names made C identifiers.
  void lump_bodies(const Chain& chain) {
    const int base = chain.base;
    const std::map<int, int>& dof_of = chain.dof_of;
    const int n = static_cast<int>(dof_of.size());
    // Every link below the base: its body (0 = the base) and its frame in the body's frame.
    std::vector<int> body(links_.size(), -1);
    std::vector<Frame> in_body(links_.size(), identity_frame());
    std::vector<MassMoments> bodies(n + 1);
    std::vector<std::vector<std::string>> merged(n + 1);
    std::vector<std::string> locked, on_base;
    rd_.joints.resize(n);
    std::function<void(int)> visit = [&](int l) {
      const UrdfLink& L = links_[l];
      if (L.inertial && body[l] > 0) {
        const UrdfInertial& in = *L.inertial;
        const M3 Ic{in.inertia[0], in.inertia[3], in.inertia[4], in.inertia[3], in.inertia[1],
                    in.inertia[5], in.inertia[4], in.inertia[5], in.inertia[2]};
        bodies[body[l]] = bodies[body[l]] + body_in_parent(in.mass, {0, 0, 0}, Ic, compose(in_body[l], in.origin));
      }
      for (int j : L.child_joints) {
        const UrdfJoint& J = joints_[j];
        const int ch = J.child;
        auto dof = dof_of.find(j);
        if (dof != dof_of.end()) {
          const int k = dof->second;
          body[ch] = k;
          in_body[ch] = identity_frame();
          JointDesc& jd = rd_.joints[k - 1];
          jd.origin = compose(in_body[l], J.origin);
          if (is_identity(in_body[l].R)) jd.origin_rpy = J.rpy;
          jd.axis = J.axis;
          jd.type = J.type == "prismatic" ? JointType::prismatic : JointType::revolute;
          jd.name = J.name;
          jd.limits = J.limits;
          jd.pos = at(J.element);
          jd.source = "URDF joint '" + J.name + "' (line " + std::to_string(J.element->GetLineNum()) + "), moving link '" +
                      links_[ch].name + "'";
        } else {
          body[ch] = body[l];
          in_body[ch] = compose(in_body[l], J.origin);
          if (body[ch] > 0) merged[body[ch]].push_back(links_[ch].name);
          if (J.movable()) (body[l] > 0 ? locked : on_base).push_back(J.name);
        }
        visit(ch);
      }
    };
    body[base] = 0;
    visit(base);
    describe_bodies(chain, bodies, merged);
    warn_off_chain(chain, locked, on_base);
    // Names as C identifiers, unique.
    std::set<std::string> used;
    for (auto& jd : rd_.joints) {
      std::string id = identifier(jd.name);
      while (!used.insert(id).second) id += "_";
      jd.name = id;
    }
  }

  // Each body's mass, centre of mass and inertia about it (a link without <inertial> is
  // massless, as in URDF), and which links were merged into it.
  void describe_bodies(const Chain& chain, const std::vector<MassMoments>& bodies, const std::vector<std::vector<std::string>>& merged) {
    const int n = static_cast<int>(chain.dof_of.size());
    for (int k = 1; k <= n; ++k) {
      InertialData d;
      V3 c;
      M3 Ic;
      centre_of_mass_form(bodies[k], c, Ic);
      d.mass = bodies[k].mass;
      for (int i = 0; i < 3; ++i) d.com[i] = c[i];
      d.inertia[0] = Ic[0], d.inertia[1] = Ic[4], d.inertia[2] = Ic[8], d.inertia[3] = Ic[1], d.inertia[4] = Ic[2], d.inertia[5] = Ic[5];
      rd_.joints[k - 1].inertial = d;  // a link without <inertial> is massless (URDF)
      if (!merged[k].empty()) {
        std::string list;
        for (const auto& m : merged[k]) list += (list.empty() ? "" : ", ") + m;
        rd_.joints[k - 1].source += "; merged: " + list;
      }
    }
  }

  // What is off the chain: movable joints locked (their links merged) or ignored (on the base).
  void warn_off_chain(const Chain& chain, const std::vector<std::string>& locked, const std::vector<std::string>& on_base) {
    const int base = chain.base, tip = chain.tip;
    if (!locked.empty()) {
      std::string list;
      for (const auto& j : locked) list += (list.empty() ? "'" : ", '") + j + "'";
      rd_.warnings.push_back(file_ + ": warning: movable joints off the chain from '" + links_[base].name + "' to '" +
                             links_[tip].name + "' are locked at zero and their links merged into the chain's bodies: " + list);
    }
    if (!on_base.empty()) {
      std::string list;
      for (const auto& j : on_base) list += (list.empty() ? "'" : ", '") + j + "'";
      rd_.warnings.push_back(file_ + ": warning: movable joints off the chain on the base link '" + links_[base].name +
                             "' are ignored (what they carry does not move with the chain): " + list);
    }
  }

  std::string file_;
  RobotDescription& rd_;
  tinyxml2::XMLDocument doc_;
  const XMLElement* robot_ = nullptr;
  std::vector<UrdfLink> links_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int> link_index_;
};

}  // namespace

RobotDescription parse_urdf_text(const std::string& text, const std::string& file, const ChainSelection& chain) {
  RobotDescription rd;
  rd.file = file;
  rd.file_sha256 = sha256_hex(text);
  rd.convention = Convention::general;
  rd.reference = InertialReference::own_frame;
  rd.gravity[0] = 0, rd.gravity[1] = 0, rd.gravity[2] = GiNaC::numeric(-981, 100);
  UrdfReader r(file, rd);
  r.read(text);
  const char* name = r.robot()->Attribute("name");
  if (!name || !*name) r.fail(r.robot(), "<robot> has no 'name' attribute");
  rd.name = identifier(name);
  r.build(chain);
  return rd;
}

}  // namespace dynreg::gen
