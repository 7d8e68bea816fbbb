#include "identify.hpp"

#include "arrays.hpp"
#include "identify_files.hpp"
#include "made_directories.hpp"
#include "observe_files.hpp"
#include "parse.hpp"
#include "robot.hpp"
#include "simulate.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace dynreg::python {
namespace {

using Eigen::Index;

// ---- arrays in and out -------------------------------------------------------------------

// A real, finite array of shape (rows,) when cols < 0, else (rows, cols); rows < 0: any number.
// ValueError naming `name` otherwise.
py::array_t<double, py::array::c_style | py::array::forcecast> finite_array(const py::handle& value, const std::string& name,
                                                                           py::ssize_t rows, py::ssize_t cols) {
  const std::string want = "(" + (rows < 0 ? std::string("S") : std::to_string(rows)) + (cols < 0 ? ",)" : ", " + std::to_string(cols) + ")");
  py::array a = py::array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(name + " must be an array of shape " + want + ", got " + std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(name + " must be a real (float64) array of shape " + want + ", got dtype " + std::string(py::str(a.dtype())));
  const py::ssize_t ndim = cols < 0 ? 1 : 2;
  if (a.ndim() != ndim || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols))
    throw py::value_error(name + " must have shape " + want + ", got " + shape_text(a));
  auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!c) throw py::error_already_set();
  const double* d = c.data();
  for (py::ssize_t k = 0; k < c.size(); ++k)
    if (!std::isfinite(d[k])) {
      const std::string at = cols < 0 ? std::to_string(k) : std::to_string(k / cols) + ", " + std::to_string(k % cols);
      throw py::value_error(name + "[" + at + "] is " + std::to_string(d[k]) + ": every value must be finite");
    }
  return c;
}

Eigen::VectorXd vector_arg(const py::handle& value, const std::string& name, py::ssize_t rows) {
  const auto a = finite_array(value, name, rows, -1);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

// (S, cols) row-major NumPy -> S x cols Eigen.
Eigen::MatrixXd samples_arg(const py::handle& value, const std::string& name, py::ssize_t rows, py::ssize_t cols) {
  const auto a = finite_array(value, name, rows, cols);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) { return py::array_t<double>(v.size(), v.data()); }

py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto o = a.mutable_unchecked<2>();
  for (Index r = 0; r < m.rows(); ++r)
    for (Index c = 0; c < m.cols(); ++c) o(r, c) = m(r, c);
  return a;
}

// Per-sample vectors (one of q, qd, qdd) as an (S, n) array.
template <class Get>
py::array_t<double> stacked(const std::vector<ident::JointSample>& s, int n, Get get) {
  py::array_t<double> a({static_cast<py::ssize_t>(s.size()), static_cast<py::ssize_t>(n)});
  auto o = a.mutable_unchecked<2>();
  for (size_t k = 0; k < s.size(); ++k)
    for (int j = 0; j < n; ++j) o(static_cast<py::ssize_t>(k), j) = get(s[k])[j];
  return a;
}

// ---- what an argument is -----------------------------------------------------------------

// A path (str or os.PathLike) -> its text; a mapping -> nothing; anything else: TypeError.
std::optional<std::string> path_or_mapping(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || py::hasattr(value, "__fspath__"))
    return path_text(value);
  if (py::hasattr(value, "keys") && py::hasattr(value, "__getitem__")) return std::nullopt;
  throw py::type_error(name + " must be a CSV file's path or a mapping of arrays (e.g. a dict), got " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

bool has_key(const py::handle& mapping, const char* key) { return mapping.attr("__contains__")(key).cast<bool>(); }

py::object required_key(const py::handle& mapping, const std::string& name, const char* key, const char* what) {
  if (!has_key(mapping, key)) throw py::value_error(name + " has no '" + key + "' (" + what + ")");
  return mapping[key];
}

// The time of a sampled mapping: (S,) with S >= 2, increasing; at a constant step for a
// trajectory (the simulator's assumption), jitter allowed in a log (identify resamples it,
// identify/log_preparation.hpp).
Eigen::VectorXd time_arg(const py::handle& mapping, const std::string& name, bool constant_step = true) {
  const Eigen::VectorXd t = vector_arg(required_key(mapping, name, "t", "time, s"), name + "['t']", -1);
  if (t.size() < 2) throw py::value_error(name + "['t'] has " + std::to_string(t.size()) + " samples: too few");
  if (const auto f = constant_step ? ident::sampling_fault(t) : ident::time_order_fault(t))
    throw py::value_error(name + "['t'][" + std::to_string(f->sample) + "]: " + f->what);
  return t;
}

// A JointLog from {"t", "q", "tau"[, "qd", "qdd"]} (e.g. dynreg.simulate's result), or with motor
// currents "i" instead of "tau" when the robot file has drive data (as a CSV's i1..in).
ident::JointLog log_from_mapping(const py::handle& m, const std::string& name, int n, const std::vector<double>& current_gain) {
  ident::JointLog log;
  log.file = name;
  log.t = time_arg(m, name, false);
  const py::ssize_t S = log.t.size();
  log.q = samples_arg(required_key(m, name, "q", "joint positions"), name + "['q']", S, n);
  if (!has_key(m, "tau") && has_key(m, "i") && !current_gain.empty()) {
    log.tau = samples_arg(m["i"], name + "['i']", S, n);
    for (int j = 0; j < n; ++j) log.tau.col(j) *= current_gain[static_cast<size_t>(j)];
  } else {
    log.tau = samples_arg(required_key(m, name, "tau", current_gain.empty() ? "joint torques" : "joint torques, or motor currents 'i'"),
                          name + "['tau']", S, n);
  }
  for (const char* k : {"qd", "qdd"})
    if (has_key(m, k))
      (std::string(k) == "qd" ? log.qd : log.qdd) = samples_arg(m[k], name + "['" + k + "']", S, n);
  return log;
}

ident::ColumnMap column_map(const py::object& columns) {
  if (columns.is_none()) return {};
  if (py::isinstance<py::str>(columns)) return ident::parse_column_map(columns.cast<std::string>());
  const auto bad = [&] {
    return py::type_error("columns must be a mapping of str to str ({'q1': 'pos_0', ...}) or 'q1=pos_0,...', got " +
                          std::string(py::str(py::type::of(columns).attr("__name__"))));
  };
  if (!py::hasattr(columns, "items")) throw bad();
  ident::ColumnMap map;
  for (const auto& kv : columns.attr("items")()) {
    const auto pair = py::reinterpret_borrow<py::tuple>(kv);
    if (!py::isinstance<py::str>(pair[0]) || !py::isinstance<py::str>(pair[1])) throw bad();
    map[pair[0].cast<std::string>()] = pair[1].cast<std::string>();
  }
  return map;
}

ident::PreparedLog prepared_log(const Robot& robot, const py::handle& value, const std::string& name,
                                const identify_files::LogOptions& options, const std::vector<double>& gains,
                                const ident::ProcessingSettings& ps) {
  const int n = robot.loaded.dof();
  if (const auto path = path_or_mapping(value, name)) return identify_files::read_log(*path, n, gains, options, ps);
  if (!options.columns.empty()) throw py::value_error("columns= applies to CSV logs; " + name + " is a mapping of arrays");
  if (options.first_line != 1 || options.last_line != 0) throw py::value_error("rows= applies to CSV logs; " + name + " is a mapping of arrays");
  return identify_files::prepare(log_from_mapping(value, name, n, gains), options, ps);
}

// rows= as "A-B" or (A, B): the file's lines to read.
std::pair<int, int> rows_arg(const py::object& rows) {
  if (py::isinstance<py::str>(rows)) return ident::parse_line_range(rows.cast<std::string>(), "rows");
  try {
    const auto t = rows.cast<std::pair<int, int>>();
    if (t.first < 1 || t.second < t.first) throw py::value_error("rows must be 1 <= A <= B, got (" + std::to_string(t.first) + ", " + std::to_string(t.second) + ")");
    return t;
  } catch (const py::cast_error&) {
    throw py::type_error("rows must be 'A-B' or a pair (A, B) of the file's 1-based lines");
  }
}

void positive(double x, const char* name) {
  if (!(x > 0) || !std::isfinite(x)) throw py::value_error(std::string(name) + " must be a positive number, got " + std::to_string(x));
}

// Output files the C++ side writes: their folders made first, as the CLI makes them (and
// removed again, innermost first, if the files cannot be written); OSError (as the CLI's exit
// code 3) when they cannot.
template <class Write>
void write_or_oserror(const std::vector<std::string>& files, Write write) {
  try {
    OutputFolders folders(files);
    write();
    folders.keep();
  } catch (const std::runtime_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
}

// ---- the three functions -----------------------------------------------------------------

py::dict excite(const Robot& robot, const py::object& duration_arg, const ident::ExcitationSettings& st, double rate,
                const py::object& output) {
  positive(st.base_frequency, "base_frequency");
  positive(rate, "rate");
  if (st.max_evaluations < 1) throw py::value_error("evaluations must be at least 1");
  const double duration = duration_arg.is_none() ? 1 / st.base_frequency : check_scalar(duration_arg, "duration");
  positive(duration, "duration");
  if (const std::string fault = identify_files::excitation_request_fault(st, duration, rate); !fault.empty())
    throw py::value_error(fault);
  const auto limits = identify_files::excitation_limits(*robot.description);
  std::optional<identify_files::Excitation> ex;
  {
    py::gil_scoped_release nogil;  // minutes for a 6-DOF arm; the robot's code never touches Python
    ex = identify_files::excite(robot.loaded, limits, st, duration, rate);
  }
  const double dt = 1 / rate;  // the step excite sampled at and the CSV's times are multiples of
  if (!output.is_none()) write_or_oserror({path_text(output)}, [&] { ident::write_trajectory(path_text(output), ex->samples, dt); });
  const int n = robot.loaded.dof();
  const ident::FourierTrajectory& f = ex->design.trajectory;
  py::dict r;
  Eigen::VectorXd t(static_cast<Index>(ex->samples.size()));
  for (Index k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * dt;
  r["t"] = to_numpy(t);
  r["q"] = stacked(ex->samples, n, [](const ident::JointSample& s) { return s.q; });
  r["qd"] = stacked(ex->samples, n, [](const ident::JointSample& s) { return s.qd; });
  r["qdd"] = stacked(ex->samples, n, [](const ident::JointSample& s) { return s.qdd; });
  r["condition_number"] = ex->design.condition_number;
  r["evaluations"] = ex->design.evaluations;
  r["harmonics"] = f.harmonics();
  r["base_frequency"] = f.base_frequency();
  r["duration"] = duration;
  r["rate"] = rate;
  r["offsets"] = to_numpy(f.offsets());
  r["a"] = to_numpy(f.a());
  r["b"] = to_numpy(f.b());
  return r;
}

// The desired trajectory of simulate: a CSV (dynreg excite's) or {"t", "q", "qd", "qdd"}.
std::vector<ident::JointSample> desired_trajectory(const py::handle& value, int n, double* dt) {
  if (const auto path = path_or_mapping(value, "trajectory")) return ident::read_trajectory(*path, n, dt);
  const Eigen::VectorXd t = time_arg(value, "trajectory");
  *dt = (t[t.size() - 1] - t[0]) / static_cast<double>(t.size() - 1);
  const auto S = t.size();
  const Eigen::MatrixXd q = samples_arg(required_key(value, "trajectory", "q", "joint positions"), "trajectory['q']", S, n);
  const Eigen::MatrixXd qd = samples_arg(required_key(value, "trajectory", "qd", "joint velocities"), "trajectory['qd']", S, n);
  const Eigen::MatrixXd qdd = samples_arg(required_key(value, "trajectory", "qdd", "joint accelerations"), "trajectory['qdd']", S, n);
  std::vector<ident::JointSample> out(static_cast<size_t>(S));
  for (Index k = 0; k < S; ++k) out[static_cast<size_t>(k)] = {q.row(k).transpose(), qd.row(k).transpose(), qdd.row(k).transpose()};
  return out;
}

py::dict simulate(const Robot& robot, const py::object& trajectory, const py::object& pi_arg, const py::object& noise,
                  const py::object& encoder_bits, unsigned seed, const py::object& output) {
  const RobotModel& r = robot.loaded.model();
  const int n = r.dof;
  double dt = 0;
  const auto desired = desired_trajectory(trajectory, n, &dt);
  const Eigen::VectorXd pi = pi_arg.is_none() ? identify_files::nominal_base_parameters(r) : vector_arg(pi_arg, "pi", r.num_base);
  ident::SimulationSettings st;
  st.seed = seed;
  if (!noise.is_none()) {
    const py::array a = py::array::ensure(noise);
    if (!a) PyErr_Clear();
    const bool one = !a || a.ndim() == 0;  // one sigma for every joint (a non-number: check_scalar's TypeError)
    st.torque_noise_sigma = one ? Eigen::VectorXd::Constant(n, check_scalar(noise, "torque_noise")) : vector_arg(noise, "torque_noise", n);
    if (!st.torque_noise_sigma.allFinite() || (st.torque_noise_sigma.array() < 0).any())
      throw py::value_error("torque_noise must be finite and nonnegative");
  }
  if (!encoder_bits.is_none()) {
    if (PyBool_Check(encoder_bits.ptr()) || !PyIndex_Check(encoder_bits.ptr()))
      throw py::type_error("encoder_bits must be an integer, got " + std::string(py::str(py::type::of(encoder_bits).attr("__name__"))));
    const long long bits = PyNumber_AsSsize_t(encoder_bits.ptr(), nullptr);  // saturates on overflow
    if (PyErr_Occurred()) throw py::error_already_set();
    if (bits < 1 || bits > 62) throw py::value_error("encoder_bits must be in 1..62, got " + std::to_string(bits));
    st.encoder_step = 2 * M_PI / std::ldexp(1.0, static_cast<int>(bits));
  }
  const auto roles = ident::parameter_roles(r);
  std::optional<ident::JointLog> log;
  {
    py::gil_scoped_release nogil;
    log = ident::simulate_tracking(r, roles, pi, desired, dt, st);
  }
  if (!output.is_none()) write_or_oserror({path_text(output)}, [&] { ident::write_joint_log(path_text(output), *log); });
  py::dict d;
  d["t"] = to_numpy(log->t);
  d["q"] = to_numpy(log->q);
  d["tau"] = to_numpy(log->tau);
  return d;
}

// result.json's content as a dict (json.loads of the very text `dynreg identify` writes, so the
// keys are the same), its vectors then replaced by float64 arrays straight from the estimate, plus
// what only the data can give: the WLS covariance, each parameter's excitation, the warnings and
// the regression itself.
py::dict result_dict(const Robot& robot, const identify_files::Identification& id, const ident::ProcessingSettings& ps) {
  py::dict r = py::module_::import("json").attr("loads")(identify_files::result_json(robot.file, robot.loaded, id, ps));
  const ident::IdentificationResult& res = id.result;
  const auto replace = [&](const char* key, const py::object& value) {
    if (!r.contains(key)) throw std::logic_error(std::string("result.json has no key '") + key + "'");
    r[key] = value;
  };
  replace("base_parameters", to_numpy(res.wls.pi_hat));
  replace("std_dev", to_numpy(res.wls.std_dev));
  replace("relative_std_dev_percent", to_numpy(res.wls.relative_std_dev_percent));
  replace("ols_base_parameters", to_numpy(res.ols.pi_hat));
  replace("ols_std_dev", to_numpy(res.ols.std_dev));
  replace("noise_std_dev_per_joint", to_numpy(res.wls.joint_sigma));
  replace("condition_number", py::float_(res.wls.condition_number));
  replace("rms_identification", to_numpy(res.rms_identification));
  replace("rms_validation", res.rms_validation.size() ? py::object(to_numpy(res.rms_validation)) : py::object(py::none()));
  replace("consistent_standard_parameters", to_numpy(res.consistent.theta));
  replace("consistent_base_parameters", to_numpy(res.consistent.pi));
  r["covariance"] = to_numpy(res.wls.covariance);
  r["excitation"] = to_numpy(res.wls.excitation);
  r["warnings"] = res.warnings;
  py::dict reg;
  reg["W"] = to_numpy(id.data.W);
  reg["y"] = to_numpy(id.data.y);
  reg["joint_of_row"] = id.data.joint_of_row;
  reg["t"] = to_numpy(id.data.t);
  r["regression"] = reg;
  return r;
}

// rows=, skip_bad_rows=, rate=, trim=: how identify() and identify_payload() read a log.
identify_files::LogOptions log_options(const py::object& rows, bool skip_bad_rows, const py::object& rate, bool trim) {
  identify_files::LogOptions lo;
  if (!rows.is_none()) std::tie(lo.first_line, lo.last_line) = rows_arg(rows);
  lo.skip_bad_rows = skip_bad_rows, lo.trim = trim;
  if (!rate.is_none()) {
    lo.rate_hz = check_scalar(rate, "rate");
    positive(lo.rate_hz, "rate");
  }
  return lo;
}

// Torque per unit current: drive_gains= if given, else the robot file's drive data.
std::vector<double> log_gains(const Robot& robot, const py::object& drive_gains) {
  if (drive_gains.is_none()) return identify_files::current_gains(*robot.description);
  const Eigen::VectorXd g = vector_arg(drive_gains, "drive_gains", -1);
  return identify_files::checked_drive_gains({g.data(), g.data() + g.size()}, robot.loaded.dof(), "drive_gains");
}

struct IdentifyOutputs {
  py::object output, robot_out, plot;
};

// loaded= and payload_mass=: the drive-gain calibration (`--loaded --payload-mass
// --calibrate-drive-gains`), both or neither.
struct Calibration {
  py::object loaded, payload_mass;
};

py::dict identify(const Robot& robot, const py::object& data, const py::object& validate, const py::object& columns,
                  const identify_files::LogOptions& log, const py::object& drive_gains, const ident::ProcessingSettings& ps,
                  const IdentifyOutputs& files, const Calibration& calibration) {
  if (calibration.loaded.is_none() != calibration.payload_mass.is_none())
    throw py::value_error("loaded= and payload_mass= go together (the drive-gain calibration)");
  double payload_mass = 0;
  if (!calibration.payload_mass.is_none()) {
    payload_mass = check_scalar(calibration.payload_mass, "payload_mass");
    positive(payload_mass, "payload_mass");
  }
  positive(ps.cutoff_hz, "cutoff_hz");
  positive(ps.reversal_velocity, "reversal_velocity");
  if (files.output.is_none() && !(files.robot_out.is_none() && files.plot.is_none()))
    throw py::value_error("robot_out= and plot= are written next to output= (result.json): give output= too");
  std::optional<identify_files::OutputPaths> paths;
  if (!files.output.is_none()) {
    const auto opt = [](const py::object& o) { return o.is_none() ? std::nullopt : std::optional<std::string>(path_text(o)); };
    paths = identify_files::output_paths(path_text(files.output), opt(files.robot_out), opt(files.plot));
    if (identify_files::overwrites_robot_file(*paths, robot.absolute))
      throw py::value_error("the identified robot file would overwrite " + robot.file + " (use robot_out=)");
  }
  identify_files::LogOptions lo = log;
  lo.columns = column_map(columns);
  const gen::RobotDescription& d = *robot.description;
  const std::vector<double> gains = log_gains(robot, drive_gains);
  const ident::PreparedLog prepared = prepared_log(robot, data, "data", lo, gains, ps);
  std::optional<ident::PreparedLog> val;
  if (!validate.is_none()) val = prepared_log(robot, validate, "validate", lo, gains, ps);
  std::optional<identify_files::Identification> id;
  {
    py::gil_scoped_release nogil;
    id = identify_files::identify(robot.loaded, prepared, val ? &*val : nullptr, ps);
  }
  if (!calibration.loaded.is_none()) {
    const ident::PreparedLog loaded = prepared_log(robot, calibration.loaded, "loaded", lo.whole_file(), gains, ps);
    py::gil_scoped_release nogil;
    id->calibration = identify_files::calibrate_drive_gains(robot.loaded, d, prepared, loaded, gains, payload_mass, ps);
  }
  if (paths)
    write_or_oserror({paths->result, paths->robot, paths->plot},
                     [&] { identify_files::write_outputs(*paths, robot.file, robot.text, d, robot.loaded, *id, ps); });
  const py::object warn = py::module_::import("warnings").attr("warn");
  const py::object category = py::module_::import("dynreg._dynreg").attr("IdentificationWarning");
  // stacklevel 1: from C++, the first Python frame is already the caller's.
  for (const auto& w : id->result.warnings) warn(prepared.report.file + ": " + w, category, 1);
  return result_dict(robot, *id, ps);
}

// payload.json's content as a dict (the text `dynreg identify-payload` writes, parsed).
py::dict identify_payload(const Robot& robot, const py::object& data, const py::object& unloaded, const py::object& mass,
                          const py::object& columns, const identify_files::LogOptions& log, const py::object& drive_gains,
                          const ident::ProcessingSettings& ps, const py::object& output, const py::object& robot_out) {
  positive(ps.cutoff_hz, "cutoff_hz");
  positive(ps.reversal_velocity, "reversal_velocity");
  ident::PayloadSettings st;
  if (!mass.is_none()) {
    st.mass = check_scalar(mass, "mass");
    positive(*st.mass, "mass");
  }
  identify_files::LogOptions lo = log;
  lo.columns = column_map(columns);
  const gen::RobotDescription& d = *robot.description;
  const std::vector<double> gains = log_gains(robot, drive_gains);
  const ident::PreparedLog loaded = prepared_log(robot, data, "data", lo, gains, ps);
  std::optional<ident::PreparedLog> un;
  if (!unloaded.is_none()) un = prepared_log(robot, unloaded, "unloaded", lo.whole_file(), gains, ps);
  std::optional<identify_files::PayloadRun> run;
  {
    py::gil_scoped_release nogil;
    run = identify_files::identify_payload(robot.loaded, d, loaded, un ? &*un : nullptr, ps, st);
  }
  std::vector<std::string> payload_files;
  for (const py::object* o : {&output, &robot_out})
    if (!o->is_none()) payload_files.push_back(path_text(*o));
  if (!payload_files.empty())
    write_or_oserror(payload_files, [&] {
      const auto opt = [](const py::object& o) { return o.is_none() ? std::nullopt : std::optional<std::string>(path_text(o)); };
      if (!robot_out.is_none() && identify_files::overwrites(path_text(robot_out), robot.absolute))
        throw std::runtime_error("robot_out would overwrite " + robot.file);
      identify_files::write_payload_outputs(opt(output), opt(robot_out), robot.file, robot.text, d, robot.loaded, *run, loaded.report.file);
    });
  return py::module_::import("json").attr("loads")(identify_files::payload_json(robot.file, robot.loaded, *run));
}

// A log as it comes for the observer: a CSV path (read, not prepared) or a mapping of arrays.
ident::JointLog raw_log(const Robot& robot, const py::handle& value, const std::string& name, const identify_files::LogOptions& options,
                        const std::vector<double>& gains) {
  const int n = robot.loaded.dof();
  if (const auto path = path_or_mapping(value, name)) return identify_files::read_raw_log(*path, n, gains, options);
  if (!options.columns.empty()) throw py::value_error("columns= applies to CSV logs; " + name + " is a mapping of arrays");
  return log_from_mapping(value, name, n, gains);
}

// residual.json's content as a dict, with the residual itself: 't' (S,), 'r' (S, n), 'collision' (S,).
py::dict observe(const Robot& robot, const py::object& data, const py::object& calibrate, const py::object& gain, double margin,
                 const py::object& columns, const identify_files::LogOptions& log, const py::object& drive_gains, const py::object& output) {
  observe_files::ObserveSettings st;
  if (py::isinstance<py::float_>(gain) || py::isinstance<py::int_>(gain)) {
    st.gain = {check_scalar(gain, "gain")};
  } else {
    const Eigen::VectorXd K = vector_arg(gain, "gain", -1);
    st.gain.assign(K.data(), K.data() + K.size());
  }
  if (const std::string fault = observe_files::gain_count_fault(st, robot.loaded.dof()); !fault.empty()) throw py::value_error(fault);
  for (double k : st.gain) positive(k, "gain");
  positive(margin, "margin");
  st.margin = margin;
  identify_files::LogOptions lo = log;
  lo.columns = column_map(columns);
  const std::vector<double> gains = log_gains(robot, drive_gains);
  std::vector<ident::JointLog> free_logs;
  if (!calibrate.is_none()) {
    if (py::isinstance<py::str>(calibrate) || py::hasattr(calibrate, "items"))
      throw py::type_error("calibrate must be a list of collision-free logs (paths or mappings of arrays)");
    for (const auto& c : calibrate) free_logs.push_back(raw_log(robot, c, "calibrate", lo.whole_file(), gains));
    if (free_logs.empty()) throw py::value_error("calibrate is an empty list");
  }
  const observe_files::ObserveRun run = observe_files::observe(robot.loaded.model(), raw_log(robot, data, "data", lo, gains), free_logs, st);
  if (!output.is_none()) write_or_oserror({path_text(output)}, [&] { observe_files::write_observe_outputs(path_text(output), run, st); });
  const std::string json = observe_files::residual_json(run.residual, run.thresholds, run.calibration, st);
  const observe_files::Residual& r = run.residual;
  const std::vector<int>& collision = run.collision;
  py::dict d = py::module_::import("json").attr("loads")(json);
  d["t"] = to_numpy(r.t);
  d["r"] = to_numpy(r.r);
  d["collision"] = py::array_t<int>(static_cast<py::ssize_t>(collision.size()), collision.data());
  return d;
}

}  // namespace

void bind_identify(py::module_& m) {
  const ident::ExcitationSettings ex;     // every default is the CLI's, from where it is defined
  const ident::SimulationSettings sim;
  const ident::ProcessingSettings proc;
  m.def(
      "excite",
      [](const Robot& robot, const py::object& duration, int harmonics, double base_frequency, double rate, int evaluations,
         unsigned seed, const std::string& method, const py::object& output) {
        ident::ExcitationSettings st;
        st.harmonics = harmonics, st.base_frequency = base_frequency, st.max_evaluations = evaluations, st.seed = seed;
        try {
          st.method = identify_files::excitation_method(method);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        return excite(robot, duration, st, rate, output);
      },
      py::arg("robot"), py::kw_only(), py::arg("duration") = py::none(), py::arg("harmonics") = ex.harmonics,
      py::arg("base_frequency") = ex.base_frequency, py::arg("rate") = ex.sample_rate, py::arg("evaluations") = ex.max_evaluations,
      py::arg("seed") = ex.seed, py::arg("method") = "slsqp", py::arg("output") = py::none(),
      ("excite(robot, *, duration=None, harmonics=" + std::to_string(ex.harmonics) + ", base_frequency=" + py::repr(py::float_(ex.base_frequency)).cast<std::string>() +
       ", rate=" + py::repr(py::float_(ex.sample_rate)).cast<std::string>() + ", evaluations=" + std::to_string(ex.max_evaluations) +
       ", seed=" + std::to_string(ex.seed) +
       ", method='slsqp', output=None) -> dict\n\n"
       "`dynreg excite`: an exciting trajectory for identification, a finite Fourier series per joint\n"
       "(Swevers et al. 1997) starting and ending at rest, whose coefficients minimize the condition\n"
       "number of the stacked base regressor W over one period, within the robot file's joint limits\n"
       "(position, velocity, acceleration, and effort with the nominal parameters).\n"
       "  method: 'slsqp' (NLopt SLSQP, exact gradients of a smooth bound on cond(W) through the\n"
       "    generated regressor tangent) or 'cobyla' (NLopt COBYLA, derivative-free)\n"
       "  duration: seconds, a whole number of periods 1/base_frequency (default one period)\n"
       "  rate: samples per second of the returned trajectory\n"
       "  output: a path to also write the trajectory to as `dynreg excite -o` does (CSV t, q, qd, qdd)\n"
       "Returns {'t': (S,), 'q', 'qd', 'qdd': (S, n), 'condition_number', 'evaluations', 'harmonics',\n"
       "'base_frequency', 'duration', 'rate', 'offsets': (n,), 'a', 'b': (n, harmonics)} (the series'\n"
       "coefficients, identify/fourier.hpp). Raises RobotFileError if a joint has no limits, Error if no\n"
       "trajectory meets them within `evaluations`, ValueError for bad settings.")
          .c_str());
  m.def(
      "simulate",
      [](const Robot& robot, const py::object& trajectory, const py::object& pi, const py::object& torque_noise,
         const py::object& encoder_bits, unsigned seed, const py::object& output) {
        return simulate(robot, trajectory, pi, torque_noise, encoder_bits, seed, output);
      },
      py::arg("robot"), py::arg("trajectory"), py::kw_only(), py::arg("pi") = py::none(), py::arg("torque_noise") = py::none(),
      py::arg("encoder_bits") = py::none(), py::arg("seed") = sim.seed, py::arg("output") = py::none(),
      ("simulate(robot, trajectory, *, pi=None, torque_noise=None, encoder_bits=None, seed=" + std::to_string(sim.seed) +
       ", output=None) -> dict\n\n"
       "`dynreg simulate`: the arm tracking `trajectory` in free motion under computed torque on the\n"
       "true model, and what an encoder and a torque sensor log (identify/simulate.hpp).\n"
       "  trajectory: excite()'s result, any mapping with 't': (S,) at a constant step and 'q', 'qd',\n"
       "    'qdd': (S, n), or a CSV path (dynreg excite's format)\n"
       "  pi: the true base parameters (p,) (default: the robot file's nominal ones)\n"
       "  torque_noise: sigma of the Gaussian torque noise, one float or (n,) (default none)\n"
       "  encoder_bits: positions rounded to 2 pi / 2**bits (default: an 18-bit encoder)\n"
       "  output: a path to also write the log to, as `dynreg simulate -o` does\n"
       "Returns the log {'t': (S,), 'q': (S, n), 'tau': (S, n)}, ready for identify().")
          .c_str());
  m.def(
      "identify",
      [](const Robot& robot, const py::object& data, const py::object& validate, const py::object& columns, double cutoff_hz,
         double reversal_velocity, const py::object& output, const py::object& robot_out, const py::object& plot,
         const py::object& rows, bool skip_bad_rows, const py::object& rate, bool trim, const py::object& drive_gains,
         const py::object& loaded, const py::object& payload_mass) {
        ident::ProcessingSettings ps;
        ps.cutoff_hz = cutoff_hz, ps.reversal_velocity = reversal_velocity;
        const identify_files::LogOptions lo = log_options(rows, skip_bad_rows, rate, trim);
        return identify(robot, data, validate, columns, lo, drive_gains, ps, {output, robot_out, plot}, {loaded, payload_mass});
      },
      py::arg("robot"), py::arg("data"), py::arg("validate") = py::none(), py::kw_only(), py::arg("columns") = py::none(),
      py::arg("cutoff_hz") = proc.cutoff_hz, py::arg("reversal_velocity") = proc.reversal_velocity, py::arg("output") = py::none(),
      py::arg("robot_out") = py::none(), py::arg("plot") = py::none(), py::arg("rows") = py::none(),
      py::arg("skip_bad_rows") = false, py::arg("rate") = py::none(), py::arg("trim") = true, py::arg("drive_gains") = py::none(),
      py::arg("loaded") = py::none(), py::arg("payload_mass") = py::none(),
      ("identify(robot, data, validate=None, *, columns=None, cutoff_hz=" + py::repr(py::float_(proc.cutoff_hz)).cast<std::string>() +
       ", reversal_velocity=" + py::repr(py::float_(proc.reversal_velocity)).cast<std::string>() +
       ", output=None, robot_out=None, plot=None, rows=None, skip_bad_rows=False, rate=None, trim=True, "
       "drive_gains=None, loaded=None, payload_mass=None) -> dict\n\n"
       "`dynreg identify`: the base parameters from a joint log by weighted least squares after\n"
       "zero-phase filtering (cut-off cutoff_hz), parallel filtering of the regressor, decimation and\n"
       "removal of samples near velocity reversals, and a physically consistent estimate\n"
       "(log-Cholesky pseudo-inertias, Levenberg-Marquardt; identify/identification.hpp).\n"
       "  data, validate: a CSV path (t, q1..qn, [qd.., qdd..], tau1..taun or motor currents i1..in\n"
       "    with drive data in the robot file or drive_gains; columns: {'q1': 'pos_0', ...} or\n"
       "    'q1=pos_0,...' for other names, 't=1,q=2-7,i=14-19' by 1-based index for a log without a\n"
       "    header), or a mapping {'t': (S,), 'q': (S, n), 'tau': (S, n)[, 'qd', 'qdd']} such as\n"
       "    simulate()'s result\n"
       "  rows: 'A-B' or (A, B), the file's lines to read; skip_bad_rows: leave corrupted rows out\n"
       "    (reported in 'skipped_rows') instead of raising DataError; trim: drop the rest at both ends;\n"
       "    rate: resample onto this rate (Hz; default: the median step, jittered logs only);\n"
       "    drive_gains: (n,) torque per unit current, instead of the robot file's drive data\n"
       "  loaded, payload_mass: the same motion with a payload of that mass: the drive gains calibrated\n"
       "    from the pair ('drive_gains', 'drive_gains_std_dev', as --calibrate-drive-gains)\n"
       "  output: a path to also write result.json, the identified robot file (robot_out, default\n"
       "    output's sibling .yaml) and the torque plot (plot, default sibling .png, gnuplot) to, all\n"
       "    or none, as `dynreg identify -o` does\n"
       "Returns result.json's content with its vectors as float64 arrays ('base_parameters',\n"
       "'std_dev', 'relative_std_dev_percent', 'condition_number', 'rms_identification',\n"
       "'rms_validation', 'consistent_standard_parameters', ...), plus 'covariance' (p, p),\n"
       "'excitation' (p,), 'warnings' and 'regression' {'W', 'y', 'joint_of_row', 't'}. A badly\n"
       "excited parameter gives an IdentificationWarning naming it. Raises DataError\n"
       "('file:line:column: ...') for a bad log, ValueError for bad arrays or settings.")
          .c_str());
  m.def(
      "observe",
      [](const Robot& robot, const py::object& data, const py::object& calibrate, const py::object& gain, double margin,
         const py::object& columns, const py::object& rows, bool skip_bad_rows, const py::object& drive_gains, const py::object& output) {
        const identify_files::LogOptions lo = log_options(rows, skip_bad_rows, py::none(), true);
        return observe(robot, data, calibrate, gain, margin, columns, lo, drive_gains, output);
      },
      py::arg("robot"), py::arg("data"), py::kw_only(), py::arg("calibrate") = py::none(), py::arg("gain") = observe_files::ObserveSettings().gain[0],
      py::arg("margin") = observe_files::ObserveSettings().margin, py::arg("columns") = py::none(), py::arg("rows") = py::none(),
      py::arg("skip_bad_rows") = false, py::arg("drive_gains") = py::none(), py::arg("output") = py::none(),
      "observe(robot, data, *, calibrate=None, gain=20.0, margin=2.0, columns=None, rows=None, skip_bad_rows=False,\n"
      "        drive_gains=None, output=None) -> dict\n\n"
      "`dynreg observe`: the momentum observer (the robot file's B, g, C^T qd and friction) over a log as\n"
      "it comes (a CSV path or a mapping of arrays t, q, qd, tau or i; not trimmed, not resampled,\n"
      "restarted after gaps). calibrate: collision-free logs; thresholds = margin x max |r_j| on them.\n"
      "gain: K [1/s], one or one per joint (K dt <= 1). output: also write the CSV (t, r1..rn,\n"
      "collision) and the JSON beside it. Returns the JSON's content ('thresholds', 'detections'\n"
      "[{'start', 'end', 'joints'}], 'residual_rms', 'residual_max', 'collision_samples', ...) and\n"
      "'t' (S,), 'r' (S, n), 'collision' (S,). Raises DataError for a bad log or K dt > 1.");
  m.def(
      "identify_payload",
      [](const Robot& robot, const py::object& data, const py::object& unloaded, const py::object& mass, const py::object& columns,
         double cutoff_hz, double reversal_velocity, const py::object& output, const py::object& robot_out, const py::object& rows,
         bool skip_bad_rows, const py::object& rate, bool trim, const py::object& drive_gains) {
        ident::ProcessingSettings ps;
        ps.cutoff_hz = cutoff_hz, ps.reversal_velocity = reversal_velocity;
        const identify_files::LogOptions lo = log_options(rows, skip_bad_rows, rate, trim);
        return identify_payload(robot, data, unloaded, mass, columns, lo, drive_gains, ps, output, robot_out);
      },
      py::arg("robot"), py::arg("data"), py::arg("unloaded") = py::none(), py::kw_only(), py::arg("mass") = py::none(),
      py::arg("columns") = py::none(), py::arg("cutoff_hz") = proc.cutoff_hz, py::arg("reversal_velocity") = proc.reversal_velocity,
      py::arg("output") = py::none(), py::arg("robot_out") = py::none(), py::arg("rows") = py::none(),
      py::arg("skip_bad_rows") = false, py::arg("rate") = py::none(), py::arg("trim") = true, py::arg("drive_gains") = py::none(),
      ("identify_payload(robot, data, unloaded=None, *, mass=None, columns=None, cutoff_hz=" +
       py::repr(py::float_(proc.cutoff_hz)).cast<std::string>() +
       ", reversal_velocity=" + py::repr(py::float_(proc.reversal_velocity)).cast<std::string>() +
       ", output=None, robot_out=None, rows=None, skip_bad_rows=False, rate=None, trim=True, drive_gains=None) -> dict\n\n"
      "`dynreg identify-payload`: the ten inertial parameters of a payload on the last link, in its frame,\n"
      "with sigma, and a physically consistent estimate (identify/payload.hpp). data: the loaded log;\n"
      "unloaded: the same motion without the payload (then the arm's rigid body is fitted from the pair\n"
      "and friction and offsets per log; without it the robot file's arm is used, friction and offsets\n"
      "fitted on the loaded log); mass: a known mass (kg), fixed. The log arguments are identify()'s.\n"
      "output: also write payload.json; robot_out: the robot file with the payload merged into the last\n"
      "link. Returns payload.json's content: 'mass', 'com', 'inertia' {'xx', 'yy', 'zz', 'xy', 'xz', 'yz'}\n"
      "(about the COM, last-frame axes), 'std_dev' (of 'parameters', in 'parameter_names' order),\n"
      "'consistent', 'rms_loaded_without_payload', 'rms_loaded_with_payload', 'unidentifiable', ...")
          .c_str());
}

}  // namespace dynreg::python
