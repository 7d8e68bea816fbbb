#include "identify_cli.hpp"

#include "excitation.hpp"
#include "identification.hpp"
#include "model.hpp"
#include "parse.hpp"
#include "report.hpp"
#include "robot_loader.hpp"
#include "simulate.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace dynreg;

namespace dynreg::cli {

namespace {

// Bad usage: exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Options of the form "--name value" after one positional robot file.
struct Args {
  std::string robot;
  std::map<std::string, std::string> opt;

  Args(const std::string& cmd, const std::vector<std::string>& a, const std::vector<std::string>& known) {
    for (size_t i = 1; i < a.size(); ++i) {
      if (!a[i].empty() && a[i][0] == '-') {
        if (std::find(known.begin(), known.end(), a[i]) == known.end())
          throw UsageError("unknown option '" + a[i] + "' for '" + cmd + "' (try --help)");
        if (i + 1 >= a.size()) throw UsageError("option '" + a[i] + "' needs a value");
        opt[a[i]] = a[i + 1];
        ++i;
      } else if (robot.empty()) {
        robot = a[i];
      } else {
        throw UsageError("'" + cmd + "' takes one robot file, got also '" + a[i] + "'");
      }
    }
    if (robot.empty()) throw UsageError("'" + cmd + "' needs a robot file (try --help)");
  }
  bool has(const std::string& k) const { return opt.count(k) > 0; }
  std::string get(const std::string& k) const { return opt.at(k); }
  double number(const std::string& k, double fallback) const {
    if (!has(k)) return fallback;
    const std::string& v = opt.at(k);
    char* end = nullptr;
    double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || !std::isfinite(x) || x <= 0) throw UsageError("option '" + k + "' needs a positive number, got '" + v + "'");
    return x;
  }
  int integer(const std::string& k, int fallback) const {
    double x = number(k, fallback);
    if (x != std::floor(x) || x > 1e9) throw UsageError("option '" + k + "' needs a positive integer, got '" + opt.at(k) + "'");
    return static_cast<int>(x);
  }
  std::string required(const std::string& k, const std::string& cmd) const {
    if (!has(k)) throw UsageError("'" + cmd + "' needs " + k);
    return opt.at(k);
  }
};

double to_double(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

std::vector<ident::JointLimits> excitation_limits(const gen::RobotDescription& d) {
  std::vector<ident::JointLimits> out;
  for (size_t i = 0; i < d.joints.size(); ++i) {
    const auto& j = d.joints[i];
    const bool complete = j.limits && j.limits->position_min && j.limits->velocity && j.limits->acceleration;
    if (!complete)
      throw gen::InputError(j.pos, "joint " + std::to_string(i + 1) +
                                       " needs limits for dynreg excite: limits: {position: [min, max], velocity: v, acceleration: a}");
    out.push_back({*j.limits->position_min, *j.limits->position_max, *j.limits->velocity, *j.limits->acceleration, j.limits->effort});
  }
  return out;
}

Eigen::VectorXd nominal_pi(const RobotModel& r) {
  Eigen::VectorXd th(r.num_std), pi(r.num_base);
  r.nominal_standard_parameters(th.data());
  r.base_parameters(th.data(), pi.data());
  return pi;
}

void print_loading(const loader::LoadedRobot& lr) {
  if (lr.compiled_now()) std::fprintf(stderr, "dynreg: compiled %s's generated code into %s\n", lr.model().name, lr.library_path().c_str());
}

}  // namespace

static int excite(const std::vector<std::string>& a) {
  const Args args("excite", a, {"-o", "--duration", "--harmonics", "--base-frequency", "--rate", "--evaluations", "--seed"});
  const std::string out = args.required("-o", "excite");
  ident::ExcitationSettings st;
  st.base_frequency = args.number("--base-frequency", st.base_frequency);
  st.harmonics = args.integer("--harmonics", st.harmonics);
  st.max_evaluations = args.integer("--evaluations", st.max_evaluations);
  st.seed = static_cast<unsigned>(args.integer("--seed", static_cast<int>(st.seed)));
  if (st.harmonics < 2) throw UsageError("--harmonics must be at least 2 (one harmonic cannot start and end at rest)");
  const double period = 1 / st.base_frequency;
  const double duration = args.number("--duration", period);
  const double periods = duration / period;
  if (std::abs(periods - std::round(periods)) > 1e-9 * periods)
    throw UsageError("--duration " + args.get("--duration") + " is not a whole number of periods of the base frequency (1/F = " +
                     std::to_string(period) + " s): the trajectory would not end at rest");
  const double rate = args.number("--rate", st.sample_rate);
  const gen::RobotDescription desc = gen::parse_robot_file(args.robot);
  const auto limits = excitation_limits(desc);
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const ident::ExcitationResult res = ident::design_excitation(lr.model(), limits, nominal_pi(lr.model()), st);
  if (!res.feasible) {
    std::fprintf(stderr, "dynreg: excite found no trajectory within the limits in %d evaluations; nothing written\n", res.evaluations);
    return 1;
  }
  const auto samples = ident::sample_trajectory(res.trajectory, duration, 1 / rate);
  try {
    ident::write_trajectory(out, samples, 1 / rate);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  std::printf("condition number of W: %.6g (%d evaluations, %d harmonics, base frequency %g Hz, %g s at %g Hz)\n",
              res.condition_number, res.evaluations, st.harmonics, st.base_frequency, duration, rate);
  return 0;
}

namespace {

Eigen::VectorXd parse_sigma(const std::string& text, int n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !(x >= 0) || !std::isfinite(x)) throw UsageError("--torque-noise: '" + item + "' is not a nonnegative number");
    v.push_back(x);
  }
  if (v.size() == 1) v.assign(static_cast<size_t>(n), v[0]);
  if (static_cast<int>(v.size()) != n) throw UsageError("--torque-noise needs 1 or " + std::to_string(n) + " values");
  return Eigen::Map<Eigen::VectorXd>(v.data(), n);
}

}  // namespace

static int simulate(const std::vector<std::string>& a) {
  const Args args("simulate", a, {"-o", "--trajectory", "--torque-noise", "--encoder-bits", "--seed"});
  const std::string out = args.required("-o", "simulate"), traj = args.required("--trajectory", "simulate");
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const RobotModel& r = lr.model();
  ident::SimulationSettings st;
  if (args.has("--torque-noise")) st.torque_noise_sigma = parse_sigma(args.get("--torque-noise"), r.dof);
  if (args.has("--encoder-bits")) st.encoder_step = 2 * M_PI / std::pow(2.0, args.integer("--encoder-bits", 18));
  st.seed = static_cast<unsigned>(args.integer("--seed", static_cast<int>(st.seed)));
  double dt = 0;
  const auto desired = ident::read_trajectory(traj, r.dof, &dt);
  const auto roles = ident::parameter_roles(r, lr.standard_parameter_names());
  const ident::JointLog log = ident::simulate_tracking(r, roles, nominal_pi(r), desired, dt, st);
  try {
    ident::write_joint_log(out, log);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  return 0;
}

namespace {

// Joint torque per unit motor current (gear ratio x torque constant), or empty without drive data.
std::vector<double> current_gains(const gen::RobotDescription& d) {
  std::vector<double> g;
  for (const auto& j : d.joints) {
    if (!j.drive) return {};
    const double ratio = j.drive->gear_ratio ? *j.drive->gear_ratio : to_double(j.rotor->gear_ratio);
    g.push_back(ratio * j.drive->torque_constant);
  }
  return g;
}

// The reference point of each link's inertial parameters in frame-i coordinates (the model's
// JointTransform::ref, constant by construction).
std::vector<Eigen::Vector3d> reference_offsets(const gen::RobotDescription& d) {
  const gen::Model m = gen::build_model(d);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < m.n; ++i) {
    Eigen::Vector3d o;
    for (int k = 0; k < 3; ++k) {
      const GiNaC::ex c = GiNaC::evalf(m.joints[i].ref[k]);
      if (!GiNaC::is_a<GiNaC::numeric>(c)) throw std::runtime_error("the inertial reference point of link " + std::to_string(i + 1) + " is not a number");
      o[k] = GiNaC::ex_to<GiNaC::numeric>(c).to_double();
    }
    out.push_back(o);
  }
  return out;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

YAML::Node flow_list(std::initializer_list<double> v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double x : v) n.push_back(number_text(x));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// The input robot file with every joint's inertial block, rotor inertia and friction replaced by
// the consistent estimate.
std::string identified_robot_file(const std::string& robot_file, const gen::RobotDescription& d, const ident::ParameterRoles& roles,
                                  const Eigen::VectorXd& theta, const std::string& data_file) {
  YAML::Node root = YAML::LoadFile(robot_file);
  const auto offsets = reference_offsets(d);
  for (size_t i = 0; i < d.joints.size(); ++i) {
    YAML::Node j = root["joints"][i];
    const ident::LinkInertial li = ident::link_inertial(theta.data() + 10 * i, offsets[i]);
    YAML::Node in(YAML::NodeType::Map);
    in["mass"] = number_text(li.mass);
    in["com"] = flow_list({li.com[0], li.com[1], li.com[2]});
    in["inertia"] = flow_list({li.inertia[0], li.inertia[1], li.inertia[2], li.inertia[3], li.inertia[4], li.inertia[5]});
    in.SetStyle(YAML::EmitterStyle::Flow);
    j["inertial"] = in;
  }
  for (Eigen::Index k = 10 * roles.links; k < theta.size(); ++k) {
    const size_t kk = static_cast<size_t>(k);
    if (roles.rotor_joint[kk] >= 0) root["joints"][roles.rotor_joint[kk]]["rotor"]["inertia"] = number_text(theta[k]);
    if (roles.viscous_joint[kk] >= 0) root["joints"][roles.viscous_joint[kk]]["friction"]["viscous"] = number_text(theta[k]);
    if (roles.coulomb_joint[kk] >= 0) root["joints"][roles.coulomb_joint[kk]]["friction"]["coulomb"] = number_text(theta[k]);
  }
  YAML::Emitter e;
  e << root;
  return "# Identified by dynreg " DYNREG_VERSION " from " + robot_file + " and " + data_file +
         ": inertial blocks, rotor inertias and friction are the\n# physically consistent estimate (result.json: "
         "consistent_standard_parameters).\n" + std::string(e.c_str()) + "\n";
}

std::string sibling(const std::string& path, const std::string& ext) { return fs::path(path).replace_extension(ext).string(); }

}  // namespace

static int identify(const std::vector<std::string>& a) {
  const Args args("identify", a, {"-o", "--data", "--validate", "--columns", "--cutoff", "--reversal-velocity", "--robot-out", "--plot"});
  const std::string out = args.required("-o", "identify"), data_file = args.required("--data", "identify");
  const std::string robot_out = args.has("--robot-out") ? args.get("--robot-out") : sibling(out, ".yaml");
  const std::string plot = args.has("--plot") ? args.get("--plot") : sibling(out, ".png");
  if (fs::path(robot_out) == fs::path(args.robot)) throw UsageError("the identified robot file would overwrite " + args.robot + " (use --robot-out)");
  ident::ProcessingSettings ps;
  ps.cutoff_hz = args.number("--cutoff", ps.cutoff_hz);
  ps.reversal_velocity = args.number("--reversal-velocity", ps.reversal_velocity);
  const ident::ColumnMap columns = args.has("--columns") ? ident::parse_column_map(args.get("--columns")) : ident::ColumnMap{};
  const gen::RobotDescription desc = gen::parse_robot_file(args.robot);
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const RobotModel& r = lr.model();
  const auto roles = ident::parameter_roles(r, lr.standard_parameter_names());
  const auto gains = current_gains(desc);
  const ident::JointLog log = ident::read_joint_log(data_file, r.dof, columns, gains);
  const ident::RegressionData data = ident::build_regression(r, roles, log, ps);
  std::optional<ident::RegressionData> val;
  if (args.has("--validate"))
    val = ident::build_regression(r, roles, ident::read_joint_log(args.get("--validate"), r.dof, columns, gains), ps);
  Eigen::VectorXd prior(r.num_std);
  r.nominal_standard_parameters(prior.data());
  const ident::IdentificationResult res =
      ident::identify(r, roles, lr.base_parameter_names(), data, val ? &*val : nullptr, prior, ps, ident::ConsistencySettings{});
  for (const auto& w : res.warnings) std::fprintf(stderr, "%s: %s\n", data_file.c_str(), w.c_str());

  ident::ResultSummary sum{args.robot, data_file, args.has("--validate") ? args.get("--validate") : "", lr.base_parameter_names(),
                           lr.standard_parameter_names(), &res, &data, ps};
  try {
    ident::StagedOutputs staged;
    staged.stage_text(out, ident::result_json(sum));
    staged.stage_text(robot_out, identified_robot_file(args.robot, desc, roles, res.consistent.theta, data_file));
    const ident::RegressionData& shown = val ? *val : data;
    const std::string png = staged.stage_name(plot);
    ident::write_torque_plot(png, shown, res.wls.pi_hat,
                             std::string("dynreg identify: ") + r.name + ", " + (val ? "validation log " : "identification log ") +
                                 (val ? args.get("--validate") : data_file),
                             "gnuplot");
    staged.commit();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  double worst = 0;
  for (Eigen::Index i = 0; i < res.wls.relative_std_dev_percent.size(); ++i)
    if (std::find(res.wls.badly_excited.begin(), res.wls.badly_excited.end(), i) == res.wls.badly_excited.end())
      worst = std::max(worst, res.wls.relative_std_dev_percent[i]);
  std::printf("condition number of W: %.6g; %ld equations; largest relative std dev %.3g %%\n", res.wls.condition_number,
              static_cast<long>(data.W.rows()), worst);
  auto print_rms = [&](const char* what, const Eigen::VectorXd& v) {
    std::printf("%s torque RMS per joint:", what);
    for (Eigen::Index j = 0; j < v.size(); ++j) std::printf(" %.4g", v[j]);
    std::printf("\n");
  };
  print_rms("identification", res.rms_identification);
  if (val) print_rms("validation", res.rms_validation);
  std::printf("physically consistent estimate: %s (pi^ %s consistent: nearest consistent pi at %.3g sigma)\n", robot_out.c_str(),
              res.consistent.pi_hat_consistent ? "is" : "is not", res.consistent.distance_sigma);
  return 0;
}

namespace {

// Errors to exit codes: bad input files 1, bad usage 2 (unwritable outputs return 3 directly).
int guarded(int (*command)(const std::vector<std::string>&), const std::vector<std::string>& args) {
  try {
    return command(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 2;
  } catch (const gen::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const loader::RobotFileError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const ident::DataError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const loader::LoadError& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int excite_command(const std::vector<std::string>& a) { return guarded(excite, a); }
int simulate_command(const std::vector<std::string>& a) { return guarded(simulate, a); }
int identify_command(const std::vector<std::string>& a) { return guarded(identify, a); }

}  // namespace dynreg::cli
