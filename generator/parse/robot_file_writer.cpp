// The robot-file format written back (see robot_file_writer.hpp).
#include "robot_file_writer.hpp"
#include "exact_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace dynreg::gen {

using GiNaC::ex;

namespace {

std::string list(std::initializer_list<ex> v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + exact_text(e);
  return "[" + s + "]";
}

bool same(const M3& A, const M3& B) {
  for (int e = 0; e < 9; ++e)
    if (!(A[e] - B[e]).expand().is_zero()) return false;
  return true;
}

double value(const ex& e) { return exact::to_double(e); }

// rpy of a rotation composed of several URDF origins: read off numerically, then snapped; exact
// when the rotation is one rpy of the snapped angles (all multiples of pi/2, as in most URDFs).
std::array<ex, 3> rpy_of(const M3& R, bool& exact) {
  const double r = std::atan2(value(R[7]), value(R[8]));
  const double p = std::atan2(-value(R[6]), std::hypot(value(R[7]), value(R[8])));
  const double y = std::atan2(value(R[3]), value(R[0]));
  std::array<ex, 3> out;
  const double a[3] = {r, p, y};
  for (int k = 0; k < 3; ++k) {
    bool snapped = false;
    out[k] = snap_angle(GiNaC::numeric(fmt::format("{:.17g}", a[k]).c_str()), snapped);
  }
  exact = same(rotation_rpy(out[0], out[1], out[2]), R);
  return out;
}

std::string limits_text(const JointLimits& l) {
  std::string s;
  auto add = [&](const std::string& t) { s += (s.empty() ? "" : ", ") + t; };
  if (l.position_min) add(fmt::format("position: [{}, {}]", *l.position_min, *l.position_max));
  if (l.velocity) add(fmt::format("velocity: {}", *l.velocity));
  if (l.acceleration) add(fmt::format("acceleration: {}", *l.acceleration));
  if (l.effort) add(fmt::format("effort: {}", *l.effort));
  return "{" + s + "}";
}

}  // namespace

std::string robot_file_text(const RobotDescription& rd, const std::string& command) {
  const std::string file = rd.file.substr(rd.file.find_last_of('/') + 1);
  std::string t;
  t += fmt::format("# Converted by dynreg {} from {} (sha256 {}):\n#   {}\n", DYNREG_VERSION, file, rd.file_sha256, command);
  if (!rd.chain_base.empty())
    t += fmt::format("# The chain from link '{}' to link '{}'. Links behind fixed joints (and behind movable joints\n"
                     "# off the chain, locked at zero) are merged exactly into the body they move with. Frame j is\n"
                     "# the frame of the link joint j moves; inertial data are in it. Add rotors, friction or a\n"
                     "# declared base-parameter set here and go on with `dynreg generate`.\n",
                     rd.chain_base, rd.chain_tip);
  t += fmt::format("name: {}\nconvention: general\ninertial_reference: {}\n", rd.name,
                   rd.reference == InertialReference::own_frame ? "own_frame" : "previous_frame");
  t += fmt::format("gravity: {}\n", list({rd.gravity[0], rd.gravity[1], rd.gravity[2]}));
  t += "joints:\n";
  for (const JointDesc& jd : rd.joints) {
    if (!jd.source.empty()) t += "  # " + jd.source + "\n";
    t += fmt::format("  - name: {}\n    type: {}\n", jd.name, jd.type == JointType::revolute ? "revolute" : "prismatic");
    std::array<ex, 3> rpy;
    bool exact = true;
    if (jd.origin_rpy) rpy = *jd.origin_rpy;
    else rpy = rpy_of(jd.origin.R, exact);
    if (!exact) t += "    # rpy of fixed joints composed, rounded to double precision\n";
    const V3& p = jd.origin.p;
    t += fmt::format("    origin: {{xyz: {}, rpy: {}}}\n", list({p[0], p[1], p[2]}), list({rpy[0], rpy[1], rpy[2]}));
    t += fmt::format("    axis: {}\n", list({jd.axis[0], jd.axis[1], jd.axis[2]}));
    if (jd.limits) t += "    limits: " + limits_text(*jd.limits) + "\n";
    if (jd.inertial) {
      const InertialData& d = *jd.inertial;
      const auto& I = d.inertia;
      t += fmt::format("    # mass [kg], centre of mass [m], inertia about it [kg m^2]: Ixx, Iyy, Izz, Ixy, Ixz, Iyz\n");
      t += fmt::format("    inertial: {{mass: {}, origin: {{xyz: {}}},\n               inertia: {}}}\n", exact_text(d.mass),
                       list({d.com[0], d.com[1], d.com[2]}), list({I[0], I[1], I[2], I[3], I[4], I[5]}));
    }
  }
  return t;
}

}  // namespace dynreg::gen
