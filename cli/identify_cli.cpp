#include "identify_cli.hpp"

#include "identify_files.hpp"
#include "observe_files.hpp"

#include "excitation.hpp"
#include "made_directories.hpp"
#include "identification.hpp"
#include "model.hpp"
#include "parse.hpp"
#include "report.hpp"
#include "robot_loader.hpp"
#include "simulate.hpp"
#include "standard_parameters.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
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

  std::set<std::string> flags;  // options without a value that were given

  Args(const std::string& cmd, const std::vector<std::string>& a, const std::vector<std::string>& known,
       const std::vector<std::string>& known_flags = {}) {
    for (size_t i = 1; i < a.size(); ++i) {
      if (!a[i].empty() && a[i][0] == '-') {
        if (std::find(known_flags.begin(), known_flags.end(), a[i]) != known_flags.end()) {
          flags.insert(a[i]);
          continue;
        }
        if (std::find(known.begin(), known.end(), a[i]) == known.end())
          throw UsageError("unknown option '" + a[i] + "' for '" + cmd + "' (try dynreg " + cmd + " --help)");
        if (i + 1 >= a.size()) throw UsageError("option '" + a[i] + "' needs a value");
        opt[a[i]] = a[i + 1];
        ++i;
      } else if (robot.empty()) {
        robot = a[i];
      } else {
        throw UsageError("'" + cmd + "' takes one robot file, got also '" + a[i] + "'");
      }
    }
    if (robot.empty()) throw UsageError("'" + cmd + "' needs a robot file (try dynreg " + cmd + " --help)");
  }
  bool has(const std::string& k) const { return opt.count(k) > 0; }
  bool flag(const std::string& k) const { return flags.count(k) > 0; }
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

// An output's directory cannot be made: exit code 3, before any work is done.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The folders of the files a command writes, made before the work starts so that a path that
// cannot be written fails at once (OutputError: exit 3), and removed again unless the command
// wrote its outputs (keep()).
struct OutputRoom : OutputFolders {
  explicit OutputRoom(const std::vector<std::string>& files) try : OutputFolders(files) {
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
};

void print_loading(const loader::LoadedRobot& lr) {
  if (lr.compiled_now()) std::fprintf(stderr, "dynreg: compiled %s's generated code into %s\n", lr.model().name, lr.library_path().c_str());
}

}  // namespace

static int excite(const std::vector<std::string>& a) {
  const Args args("excite", a, {"-o", "--duration", "--harmonics", "--base-frequency", "--rate", "--evaluations", "--seed", "--method"});
  const std::string out = args.required("-o", "excite");
  OutputRoom room({out});
  ident::ExcitationSettings st;
  if (args.has("--method")) {
    try {
      st.method = identify_files::excitation_method(args.get("--method"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--") + e.what());
    }
  }
  st.base_frequency = args.number("--base-frequency", st.base_frequency);
  st.harmonics = args.integer("--harmonics", st.harmonics);
  st.max_evaluations = args.integer("--evaluations", st.max_evaluations);
  st.seed = static_cast<unsigned>(args.integer("--seed", static_cast<int>(st.seed)));
  const double duration = args.number("--duration", 1 / st.base_frequency);
  const double rate = args.number("--rate", st.sample_rate);
  if (const std::string fault = identify_files::excitation_request_fault(st, duration, rate); !fault.empty())
    throw UsageError("--" + fault);
  const gen::RobotDescription desc = gen::parse_robot_file(args.robot);
  const auto limits = identify_files::excitation_limits(desc);  // before the robot is compiled
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  std::optional<identify_files::Excitation> ex;
  try {
    ex = identify_files::excite(lr, limits, st, duration, rate);
  } catch (const identify_files::NoExcitation& e) {
    std::fprintf(stderr, "dynreg: %s; nothing written\n", e.what());
    return 1;
  }
  const ident::ExcitationResult& res = ex->design;
  const auto& samples = ex->samples;
  try {
    ident::write_trajectory(out, samples, 1 / rate);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  room.keep();
  std::printf("condition number of W: %.6g (%s, %d evaluations, %d harmonics, base frequency %g Hz, %g s at %g Hz)\n",
              res.condition_number, st.method == ident::ExcitationMethod::slsqp ? "slsqp" : "cobyla", res.evaluations,
              st.harmonics, st.base_frequency, duration, rate);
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
  OutputRoom room({out});
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const RobotModel& r = lr.model();
  ident::SimulationSettings st;
  if (args.has("--torque-noise")) st.torque_noise_sigma = parse_sigma(args.get("--torque-noise"), r.dof);
  if (args.has("--encoder-bits")) st.encoder_step = 2 * M_PI / std::pow(2.0, args.integer("--encoder-bits", 18));
  st.seed = static_cast<unsigned>(args.integer("--seed", static_cast<int>(st.seed)));
  double dt = 0;
  const auto desired = ident::read_trajectory(traj, r.dof, &dt);
  const auto roles = ident::parameter_roles(r);
  const ident::JointLog log = ident::simulate_tracking(r, roles, identify_files::nominal_base_parameters(r), desired, dt, st);
  try {
    ident::write_joint_log(out, log);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  room.keep();
  return 0;
}

// The options of a log as it comes (identify, and every command reading logs).
identify_files::LogOptions log_options(const Args& args) {
  identify_files::LogOptions o;
  if (args.has("--columns")) {
    try {
      o.columns = ident::parse_column_map(args.get("--columns"));
    } catch (const ident::DataError& e) {
      throw UsageError(e.what());  // the map itself is malformed: nothing was read yet
    }
  }
  if (args.has("--rows")) {
    try {
      const auto [a, b] = ident::parse_line_range(args.get("--rows"), "--rows");
      o.first_line = a, o.last_line = b;
    } catch (const ident::DataError& e) {
      throw UsageError(e.what());
    }
  }
  o.skip_bad_rows = args.flag("--skip-bad-rows");
  o.trim = !args.flag("--no-trim");
  o.rate_hz = args.number("--rate", 0);
  return o;
}

void print_preparation(const ident::PreparationReport& r) {
  for (const auto& line : ident::describe(r)) std::printf("%s\n", line.c_str());
}

// Drive gains from the robot file, or --drive-gains (a bad list is bad usage).
static std::vector<double> drive_gains(const Args& args, const gen::RobotDescription& desc, int dof) {
  if (!args.has("--drive-gains")) return identify_files::current_gains(desc);
  try {
    return identify_files::parse_drive_gains(args.get("--drive-gains"), dof);
  } catch (const ident::DataError& e) {
    throw UsageError(e.what());
  }
}

static int identify(const std::vector<std::string>& a) {
  const Args args("identify", a,
                  {"-o", "--data", "--validate", "--columns", "--cutoff", "--reversal-velocity", "--robot-out", "--plot", "--rows",
                   "--rate", "--drive-gains", "--loaded", "--payload-mass"},
                  {"--skip-bad-rows", "--no-trim", "--calibrate-drive-gains"});
  const std::string data_file = args.required("--data", "identify");
  const bool calibrate = args.flag("--calibrate-drive-gains");
  if (calibrate != (args.has("--loaded") && args.has("--payload-mass")) || args.has("--loaded") != args.has("--payload-mass"))
    throw UsageError("--calibrate-drive-gains, --loaded LOADED.csv and --payload-mass M go together");
  const double payload_mass = calibrate ? args.number("--payload-mass", 0) : 0;
  if (calibrate && !(payload_mass > 0)) throw UsageError("--payload-mass must be positive, got '" + args.get("--payload-mass") + "'");
  const auto optional = [&](const std::string& k) { return args.has(k) ? std::optional<std::string>(args.get(k)) : std::nullopt; };
  const identify_files::OutputPaths paths =
      identify_files::output_paths(args.required("-o", "identify"), optional("--robot-out"), optional("--plot"));
  if (identify_files::overwrites_robot_file(paths, args.robot))
    throw UsageError("the identified robot file would overwrite " + args.robot + " (use --robot-out)");
  OutputRoom room({paths.result, paths.robot, paths.plot});
  ident::ProcessingSettings ps;
  ps.cutoff_hz = args.number("--cutoff", ps.cutoff_hz);
  ps.reversal_velocity = args.number("--reversal-velocity", ps.reversal_velocity);
  const identify_files::LogOptions lo = log_options(args);
  const std::string robot_text = gen::read_robot_file_text(args.robot);
  const gen::RobotDescription desc = gen::parse_robot_source(robot_text, args.robot);
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const RobotModel& r = lr.model();
  const std::vector<double> gains = drive_gains(args, desc, r.dof);
  const ident::PreparedLog log = identify_files::read_log(data_file, r.dof, gains, lo, ps);
  std::optional<ident::PreparedLog> val_log;
  if (args.has("--validate")) val_log = identify_files::read_log(args.get("--validate"), r.dof, gains, lo, ps);
  print_preparation(log.report);
  if (val_log) print_preparation(val_log->report);
  identify_files::Identification id = identify_files::identify(lr, log, val_log ? &*val_log : nullptr, ps);
  if (calibrate) {
    const ident::PreparedLog loaded = identify_files::read_log(args.get("--loaded"), r.dof, gains, lo.whole_file(), ps);
    print_preparation(loaded.report);
    id.calibration = identify_files::calibrate_drive_gains(lr, desc, log, loaded, gains, payload_mass, ps);
  }
  const ident::IdentificationResult& res = id.result;
  const ident::RegressionData& data = id.data;
  const bool val = id.validation.has_value();
  const auto print_segments = [&](const ident::PreparationReport& rep, const ident::RegressionData& d) {
    if (rep.segments.size() < 2) return;
    for (size_t k = 0; k < rep.segments.size(); ++k)
      std::printf("%s: segment %zu (lines %d-%d, %.3g s): %d equations%s\n", rep.file.c_str(), k + 1, rep.segments[k].lines.first,
                  rep.segments[k].lines.last, rep.segments[k].duration, d.segment_equations[k],
                  d.segment_equations[k] ? "" : " (shorter than the filters' edges at both ends)");
  };
  print_segments(id.data_log, data);
  if (val) print_segments(*id.validation_log, *id.validation);
  for (const auto& w : res.warnings) std::fprintf(stderr, "%s: %s\n", data_file.c_str(), w.c_str());
  try {
    identify_files::write_outputs(paths, args.robot, robot_text, desc, lr, id, ps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  room.keep();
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
  std::printf("physically consistent estimate: %s (pi^ %s consistent: nearest consistent pi at %.3g sigma)\n", paths.robot.c_str(),
              res.consistent.pi_hat_consistent ? "is" : "is not", res.consistent.distance_sigma);
  if (id.calibration) {
    std::printf("drive gains (payload %.4g kg):", payload_mass);
    for (size_t j = 0; j < id.calibration->gains.size(); ++j)
      std::printf(" %.5g +- %.2g", id.calibration->gains[j], id.calibration->std_dev[j]);
    std::printf("\n");
  }
  return 0;
}

static void print_payload(const identify_files::PayloadRun& run) {
  const ident::PayloadEstimate& e = run.estimate;
  const ident::LinkInertial li = ident::link_inertial(e.phi.data(), run.reference_offset);
  const ident::LinkInertial lc = ident::link_inertial(e.phi_consistent.data(), run.reference_offset);
  std::printf("payload mass: %.4g%s", li.mass, run.settings.mass ? " (fixed)" : "");
  if (!run.settings.mass) std::printf(" +- %.2g", e.std_dev[0]);
  std::printf("; com in the last frame: %.4g %.4g %.4g; consistent: mass %.4g, com %.4g %.4g %.4g (%.3g sigma away)\n", li.com[0],
              li.com[1], li.com[2], lc.mass, lc.com[0], lc.com[1], lc.com[2], e.distance_sigma);
  auto rms = [](const char* what, const Eigen::VectorXd& v) {
    std::printf("loaded log torque RMS per joint, %s:", what);
    for (Eigen::Index j = 0; j < v.size(); ++j) std::printf(" %.4g", v[j]);
    std::printf("\n");
  };
  rms("arm alone", e.rms_loaded_without_payload);
  rms("with the payload", e.rms_loaded_with_payload);
  if (!e.unidentifiable.empty()) {
    std::fprintf(stderr, "warning: the logs cannot separate the payload's");
    for (int k : e.unidentifiable) std::fprintf(stderr, " %s", theta_layout::component_names[k]);
    std::fprintf(stderr, " (their estimates are meaningless: the last joints do not turn the payload about every axis)\n");
  }
}

static int identify_payload(const std::vector<std::string>& a) {
  const Args args("identify-payload", a,
                  {"-o", "--data", "--unloaded", "--mass", "--columns", "--cutoff", "--reversal-velocity", "--robot-out", "--rows",
                   "--rate", "--drive-gains"},
                  {"--skip-bad-rows", "--no-trim"});
  const std::string data_file = args.required("--data", "identify-payload");
  const std::string out = args.required("-o", "identify-payload");
  if (args.has("--robot-out") && identify_files::overwrites(args.get("--robot-out"), args.robot))
    throw UsageError("--robot-out would overwrite " + args.robot);
  std::vector<std::string> outputs = {out};
  if (args.has("--robot-out")) outputs.push_back(args.get("--robot-out"));
  OutputRoom room(outputs);
  ident::ProcessingSettings ps;
  ps.cutoff_hz = args.number("--cutoff", ps.cutoff_hz);
  ps.reversal_velocity = args.number("--reversal-velocity", ps.reversal_velocity);
  ident::PayloadSettings pset;
  if (args.has("--mass")) {
    pset.mass = args.number("--mass", 0);
    if (!(*pset.mass > 0)) throw UsageError("--mass must be positive, got '" + args.get("--mass") + "'");
  }
  const identify_files::LogOptions lo = log_options(args);
  const std::string robot_text = gen::read_robot_file_text(args.robot);
  const gen::RobotDescription desc = gen::parse_robot_source(robot_text, args.robot);
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const std::vector<double> gains = drive_gains(args, desc, lr.model().dof);
  const ident::PreparedLog loaded = identify_files::read_log(data_file, lr.model().dof, gains, lo, ps);
  std::optional<ident::PreparedLog> unloaded;
  if (args.has("--unloaded")) unloaded = identify_files::read_log(args.get("--unloaded"), lr.model().dof, gains, lo.whole_file(), ps);
  print_preparation(loaded.report);
  if (unloaded) print_preparation(unloaded->report);
  const identify_files::PayloadRun run = identify_files::identify_payload(lr, desc, loaded, unloaded ? &*unloaded : nullptr, ps, pset);
  try {
    identify_files::write_payload_outputs(out, args.has("--robot-out") ? std::optional<std::string>(args.get("--robot-out")) : std::nullopt,
                                          args.robot, robot_text, desc, lr, run, data_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  room.keep();
  print_payload(run);
  return 0;
}

// A comma-separated list of positive numbers (--gain K or K1,...,Kn).
static std::vector<double> positive_list(const Args& args, const std::string& k) {
  std::vector<double> v;
  std::stringstream ss(args.get(k));
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !std::isfinite(x) || x <= 0)
      throw UsageError("option '" + k + "' needs positive numbers separated by commas, got '" + args.get(k) + "'");
    v.push_back(x);
  }
  return v;
}

static int observe(const std::vector<std::string>& a) {
  const Args args("observe", a, {"-o", "--data", "--calibrate", "--gain", "--margin", "--columns", "--rows", "--drive-gains"},
                  {"--skip-bad-rows"});
  const std::string data_file = args.required("--data", "observe");
  const std::string out = args.required("-o", "observe");
  OutputRoom room({out});  // RESIDUAL.json goes beside it
  observe_files::ObserveSettings st;
  if (args.has("--gain")) st.gain = positive_list(args, "--gain");
  st.margin = args.number("--margin", st.margin);
  const identify_files::LogOptions lo = log_options(args);
  std::vector<std::string> calibration_files;
  if (args.has("--calibrate")) {
    std::stringstream ss(args.get("--calibrate"));
    for (std::string f; std::getline(ss, f, ',');)
      if (!f.empty()) calibration_files.push_back(f);
    if (calibration_files.empty()) throw UsageError("--calibrate needs a comma-separated list of collision-free logs");
  }
  const gen::RobotDescription desc = gen::parse_robot_source(gen::read_robot_file_text(args.robot), args.robot);
  const loader::LoadedRobot lr = loader::load_robot(args.robot);
  print_loading(lr);
  const RobotModel& m = lr.model();
  if (const std::string fault = observe_files::gain_count_fault(st, m.dof); !fault.empty()) throw UsageError("--" + fault);
  const std::vector<double> gains = drive_gains(args, desc, m.dof);
  std::vector<ident::JointLog> free_logs;
  for (const std::string& f : calibration_files) free_logs.push_back(identify_files::read_raw_log(f, m.dof, gains, lo.whole_file()));
  const observe_files::ObserveRun run = observe_files::observe(m, identify_files::read_raw_log(data_file, m.dof, gains, lo), free_logs, st);
  try {
    observe_files::write_observe_outputs(out, run, st);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  room.keep();
  const observe_files::Residual& r = run.residual;
  const std::optional<Eigen::VectorXd>& thresholds = run.thresholds;
  const std::vector<int>& collision = run.collision;
  const std::vector<observe_files::Residual>& free = run.calibration;
  std::printf("%s: %ld samples, %d observer restart(s) at gaps%s\n", r.file.c_str(), static_cast<long>(r.t.size()), r.restarts,
              r.velocities_logged ? "" : ", velocities by central differences of q");
  const Eigen::VectorXd rms = observe_files::residual_rms(r);
  std::printf("residual RMS per joint:");
  for (int j = 0; j < rms.size(); ++j) std::printf(" %.4g", rms[j]);
  std::printf("\n");
  if (thresholds) {
    std::printf("thresholds (%.3g x max |r| of %zu collision-free log(s)):", st.margin, free.size());
    for (int j = 0; j < thresholds->size(); ++j) std::printf(" %.4g", (*thresholds)[j]);
    std::printf("\n");
    const auto ds = observe_files::detections(r, *thresholds, st.merge_gap);
    std::printf("%zu detection(s), %ld collision sample(s)\n", ds.size(), static_cast<long>(std::count(collision.begin(), collision.end(), 1)));
    for (const auto& d : ds) {
      std::printf("  %.3f .. %.3f s, joints", d.start, d.end);
      for (int j : d.joints) std::printf(" %d", j);
      std::printf("\n");
    }
  }
  std::printf("wrote %s and %s\n", out.c_str(), observe_files::json_beside(out).c_str());
  return 0;
}

namespace {

// Errors to exit codes: bad input files 1, bad usage 2, an output that cannot be written 3 (its
// directory, before the work; the files themselves return 3 directly).
int guarded(int (*command)(const std::vector<std::string>&), const std::vector<std::string>& args) {
  try {
    return command(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  } catch (const InputError& e) {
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
int identify_payload_command(const std::vector<std::string>& a) { return guarded(identify_payload, a); }
int observe_command(const std::vector<std::string>& a) { return guarded(observe, a); }

}  // namespace dynreg::cli
