#include "report.hpp"

#include "json_text.hpp"

#include "process.hpp"
#include "standard_parameters.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dynreg::ident {

namespace {

using json::array;
std::string num(double v) { return json::number(v); }
std::string str(const std::string& s) { return json::string(s); }
std::string int_array(const std::vector<int>& v) { return json::array(v); }

// "mass", "com" and "inertia" about the COM of ten parameters about the reference point.
std::string body_fields(const Eigen::Matrix<double, 10, 1>& phi, const Eigen::Vector3d& offset) {
  const LinkInertial li = link_inertial(phi.data(), offset);
  return "\"mass\": " + num(li.mass) + ", \"com\": " + array(Eigen::VectorXd(li.com)) + ", \"inertia\": {\"xx\": " + num(li.inertia[0]) +
         ", \"yy\": " + num(li.inertia[1]) + ", \"zz\": " + num(li.inertia[2]) + ", \"xy\": " + num(li.inertia[3]) +
         ", \"xz\": " + num(li.inertia[4]) + ", \"yz\": " + num(li.inertia[5]) + "}";
}

std::string component_names(const std::vector<int>& components) {
  std::vector<std::string> names;
  for (int k : components) names.push_back(theta_layout::component_names[k]);
  return array(names);
}

void run(const std::vector<std::string>& args, const std::string& log) {
  const process::Outcome r = process::run(args, log);
  if (r.start_error != 0) throw std::runtime_error("cannot run '" + args[0] + "' (is gnuplot installed?)");
  std::remove(log.c_str());
  if (!r.succeeded) throw std::runtime_error("'" + args[0] + "' failed:\n" + r.output);
}

}  // namespace

std::string result_json(const ResultSummary& s) {
  const IdentificationResult& r = *s.result;
  std::vector<std::string> badly;
  for (int i : r.wls.badly_excited) badly.push_back(s.base_names[static_cast<size_t>(i)]);
  std::ostringstream o;
  o << "{\n"
    << "  \"robot_file\": " << str(s.robot_file) << ",\n"
    << "  \"data_file\": " << str(s.data_file) << ",\n"
    << "  \"validation_file\": " << (s.validation_file.empty() ? "null" : str(s.validation_file)) << ",\n"
    << "  \"estimator\": \"weighted least squares (per-joint noise variances from the OLS residual)\",\n"
    << "  \"base_parameter_names\": " << array(s.base_names) << ",\n"
    << "  \"base_parameters\": " << array(r.wls.pi_hat) << ",\n"
    << "  \"std_dev\": " << array(r.wls.std_dev) << ",\n"
    << "  \"relative_std_dev_percent\": " << array(r.wls.relative_std_dev_percent) << ",\n"
    << "  \"ols_base_parameters\": " << array(r.ols.pi_hat) << ",\n"
    << "  \"ols_std_dev\": " << array(r.ols.std_dev) << ",\n"
    << "  \"noise_std_dev_per_joint\": " << array(r.wls.joint_sigma) << ",\n"
    << "  \"condition_number\": " << num(r.wls.condition_number) << ",\n"
    << "  \"badly_excited_parameters\": " << array(badly) << ",\n"
    << "  \"rms_identification\": " << array(r.rms_identification) << ",\n"
    << "  \"rms_validation\": " << (r.rms_validation.size() ? array(r.rms_validation) : "null") << ",\n"
    << "  \"ols_rms_validation\": " << (r.rms_validation.size() ? array(r.rms_validation_ols) : "null") << ",\n"
    << "  \"consistent_rms_validation\": " << (r.rms_validation.size() ? array(r.rms_validation_consistent) : "null") << ",\n"
    << "  \"validation_torque_rms\": " << (r.rms_validation.size() ? array(r.validation_torque_rms) : "null") << ",\n"
    << "  \"standard_parameter_names\": " << array(s.standard_names) << ",\n"
    << "  \"consistent_standard_parameters\": " << array(r.consistent.theta) << ",\n"
    << "  \"consistent_base_parameters\": " << array(r.consistent.pi) << ",\n"
    << "  \"pi_hat_physically_consistent\": " << (r.consistent.pi_hat_consistent ? "true" : "false") << ",\n"
    << "  \"consistent_distance_sigma\": " << num(r.consistent.distance_sigma) << ",\n"
    << "  \"processing\": {\"cutoff_hz\": " << num(s.processing.cutoff_hz) << ", \"filter_order\": " << s.processing.filter_order
    << ", \"sample_rate_hz\": " << num(s.data->sample_rate) << ", \"decimation\": " << s.data->decimation
    << ", \"equations\": " << s.data->W.rows() << ", \"reversal_velocity\": " << num(s.processing.reversal_velocity)
    << ", \"rows_dropped_near_reversals\": " << int_array(s.data->rows_dropped) << "}";
  if (s.data_log) o << ",\n  " << log_json_fields(*s.data_log, s.data->segment_equations, "  ");
  if (s.validation_log && s.validation)
    o << ",\n  \"validation_log\": " << log_json(*s.validation_log, s.validation->segment_equations);
  if (const DriveGainSummary* g = s.drive_gains)
    o << ",\n  \"drive_gains\": " << array(g->gains) << ",\n  \"drive_gains_std_dev\": " << array(g->std_dev)
      << ",\n  \"drive_gain_calibration\": {\"loaded_log\": " << str(g->loaded_file) << ", \"payload_mass\": " << num(g->payload_mass)
      << ", \"given_drive_gains\": " << array(g->given) << ", \"payload\": {" << body_fields(g->payload->phi, g->reference_offset)
      << "}, \"rms_loaded_with_payload\": " << array(g->payload->rms_loaded_with_payload) << "}";
  o << "\n}\n";
  return o.str();
}

std::string payload_json(const PayloadSummary& s) {
  const PayloadEstimate& e = *s.estimate;
  // sigma of c = h / m (+ offset) to first order, from phi's covariance.
  Eigen::VectorXd com_sd = Eigen::VectorXd::Zero(3);
  if (e.phi[0] > 0)
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix<double, 10, 1> g = Eigen::Matrix<double, 10, 1>::Zero();
      g[0] = -e.phi[1 + k] / (e.phi[0] * e.phi[0]), g[1 + k] = 1 / e.phi[0];
      com_sd[k] = std::sqrt(std::max(0.0, g.dot(e.covariance * g)));
    }
  std::vector<int> all(theta_layout::per_link);
  for (int k = 0; k < theta_layout::per_link; ++k) all[static_cast<size_t>(k)] = k;
  std::ostringstream o;
  o << "{\n"
    << "  \"robot_file\": " << str(s.robot_file) << ",\n"
    << "  \"link\": " << s.link << ",\n"
    << "  \"frame\": " << str("the last link's frame (frame " + std::to_string(s.link) + "): com in it, inertia about the COM in its axes")
    << ",\n"
    << "  " << body_fields(e.phi, s.reference_offset) << ",\n"
    << "  \"mass_fixed\": " << (s.mass_fixed ? "true" : "false") << ",\n"
    << "  \"mass_std_dev\": " << num(e.std_dev[0]) << ", \"com_std_dev\": " << array(com_sd) << ",\n"
    << "  \"parameter_names\": " << component_names(all) << ",\n"
    << "  \"parameters\": " << array(Eigen::VectorXd(e.phi)) << ",\n"
    << "  \"std_dev\": " << array(Eigen::VectorXd(e.std_dev)) << ",\n"
    << "  \"unidentifiable\": " << component_names(e.unidentifiable) << ",\n"
    << "  \"consistent\": {" << body_fields(e.phi_consistent, s.reference_offset)
    << ", \"parameters\": " << array(Eigen::VectorXd(e.phi_consistent)) << ", \"distance_sigma\": " << num(e.distance_sigma) << "},\n"
    << "  \"rms_loaded_without_payload\": " << array(e.rms_loaded_without_payload) << ",\n"
    << "  \"rms_loaded_with_payload\": " << array(e.rms_loaded_with_payload) << ",\n"
    << "  \"arm\": "
    << str(s.unloaded_log ? "rigid body fitted from the pair, friction and offsets per log"
                          : "rigid body from the robot file, friction and offsets fitted on the loaded log")
    << ",\n"
    << "  \"equations\": " << e.equations << ",\n";
  if (e.gain_scale.size())
    o << "  \"drive_gain_scale\": " << array(e.gain_scale) << ", \"drive_gain_scale_std_dev\": " << array(e.gain_scale_std_dev) << ",\n";
  o << "  \"loaded_log\": " << log_json(*s.loaded_log, s.loaded_equations) << ",\n"
    << "  \"unloaded_log\": " << (s.unloaded_log ? log_json(*s.unloaded_log, s.unloaded_equations) : std::string("null")) << "\n}\n";
  return o.str();
}

std::string log_json(const PreparationReport& r, const std::vector<int>& equations) {
  return "{" + log_json_fields(r, equations, "    ") + "}";
}

std::string log_json_fields(const PreparationReport& r, const std::vector<int>& equations, const std::string& indent) {
  std::ostringstream o;
  const auto span = [](const std::optional<LineSpan>& l) {
    return l ? "[" + std::to_string(l->first) + ", " + std::to_string(l->last) + "]" : std::string("null");
  };
  const std::string nl = ",\n" + indent;
  o << "\"log_file\": " << str(r.file) << ", \"samples_read\": " << r.samples_read << nl << "\"skipped_rows\": [";
  for (size_t k = 0; k < r.skipped.size(); ++k)
    o << (k ? ", " : "") << "{\"line\": " << r.skipped[k].line << ", \"what\": " << str(r.skipped[k].what) << "}";
  o << "]" << nl << "\"trimmed\": {\"begin\": " << span(r.trimmed_begin) << ", \"end\": " << span(r.trimmed_end) << "}" << nl
    << "\"resampling\": {\"original_mean_step\": " << num(r.mean_step) << ", \"original_median_step\": " << num(r.median_step)
    << ", \"original_max_step\": " << num(r.max_step) << ", \"resampled\": " << (r.resampled ? "true" : "false")
    << ", \"method\": " << str(r.method()) << ", \"rate_hz\": " << num(r.rate) << "}" << nl << "\"gaps\": [";
  for (size_t k = 0; k < r.gaps.size(); ++k)
    o << (k ? ", " : "") << "{\"line\": " << r.gaps[k].first << ", \"step\": " << num(r.gaps[k].second) << "}";
  o << "]" << nl << "\"segments\": [";
  for (size_t k = 0; k < r.segments.size(); ++k)
    o << (k ? ", " : "") << "{\"first_line\": " << r.segments[k].lines.first << ", \"last_line\": " << r.segments[k].lines.last
      << ", \"duration\": " << num(r.segments[k].duration) << ", \"samples\": " << r.segments[k].samples
      << ", \"equations\": " << (k < equations.size() ? equations[k] : 0) << "}";
  o << "]" << nl << "\"velocities\": " << (r.velocities_logged ? "\"logged\"" : "\"differentiated\"");
  return o.str();
}

void write_torque_plot(const std::string& png, const RegressionData& d, const Eigen::VectorXd& pi,
                       const std::string& title, const std::string& gnuplot) {
  const int n = static_cast<int>(d.tau_measured.cols());
  const std::string dat = png + ".dat", gp = png + ".gp";
  {
    std::ofstream o(dat);
    for (Eigen::Index k = 0; k < d.t.size(); ++k) {
      const Eigen::VectorXd pred = d.Y[static_cast<size_t>(k)] * pi;
      o << num(d.t[k]);
      for (int j = 0; j < n; ++j) o << " " << num(d.tau_measured(k, j)) << " " << num(pred[j]);
      o << "\n";
    }
  }
  {
    std::ofstream o(gp);
    o << "set terminal pngcairo size 1000," << 220 * n + 80 << " font 'sans,10'\n"
      << "set termoption noenhanced\n"  // robot names have underscores, not subscripts
      << "set output '" << png << "'\n"
      << "set multiplot layout " << n << ",1 title '" << title << "'\n"
      << "set key top right\nset ylabel 'N m'\n";
    for (int j = 0; j < n; ++j) {
      if (j == n - 1) o << "set xlabel 't (s)'\n";
      o << "plot '" << dat << "' using 1:" << 2 + 2 * j << " with lines lc rgb '#999999' title 'joint " << j + 1
        << " measured', '' using 1:" << 3 + 2 * j << " with lines lw 2 lc rgb '#cc0000' title 'predicted'\n";
    }
    o << "unset multiplot\n";
  }
  try {
    run({gnuplot, gp}, png + ".log");
  } catch (...) {
    std::remove(dat.c_str()), std::remove(gp.c_str());
    throw;
  }
  std::remove(dat.c_str()), std::remove(gp.c_str());
}

std::string StagedOutputs::stage_name(const std::string& path) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  staged_.emplace_back(tmp, path);
  return tmp;
}

std::string StagedOutputs::stage_text(const std::string& path, const std::string& content) {
  const std::string tmp = stage_name(path);
  std::ofstream o(tmp, std::ios::binary);
  o << content;
  o.close();
  if (!o) throw std::runtime_error("cannot write " + path);
  return tmp;
}

void StagedOutputs::commit() {
  // Every target must be replaceable before the first rename, so that the outputs change all
  // together or not at all (a directory in the way is the failure that can be foreseen).
  for (const auto& st : staged_) {
    struct stat info {};
    if (::stat(st.second.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
      throw std::runtime_error("cannot write " + st.second + ": it exists and is not a regular file");
  }
  for (const auto& [tmp, path] : staged_)
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
  staged_.clear();
}

StagedOutputs::~StagedOutputs() {
  for (const auto& st : staged_) std::remove(st.first.c_str());
}

LinkInertial link_inertial(const double* t, const Eigen::Vector3d& o) {
  LinkInertial li{};
  li.mass = t[0];
  // A massless link (e.g. the Puma's first, whose mass the dynamics cannot see) has no centre of
  // mass: put it at the reference point.
  const Eigen::Vector3d r = li.mass > 0 ? Eigen::Vector3d(t[1] / li.mass, t[2] / li.mass, t[3] / li.mass) : Eigen::Vector3d::Zero();
  li.com = r + o;
  const double m = li.mass;
  li.inertia[0] = t[4] - m * (r[1] * r[1] + r[2] * r[2]);
  li.inertia[1] = t[7] - m * (r[0] * r[0] + r[2] * r[2]);
  li.inertia[2] = t[9] - m * (r[0] * r[0] + r[1] * r[1]);
  li.inertia[3] = t[5] + m * r[0] * r[1];
  li.inertia[4] = t[6] + m * r[0] * r[2];
  li.inertia[5] = t[8] + m * r[1] * r[2];
  return li;
}

std::array<double, 6> robot_file_inertia(const double* in) {
  std::array<double, 6> I;
  double scale = 0;
  for (int k = 0; k < 6; ++k) scale = std::max(scale, std::abs(in[k]));
  for (int k = 0; k < 6; ++k) I[k] = std::abs(in[k]) < 1e-12 * scale ? 0.0 : in[k];
  Eigen::Matrix3d M;
  M << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (scale > 0 && lowest < 1e-12 * scale)
    for (int k = 0; k < 3; ++k) I[k] += 1e-12 * scale - lowest;
  return I;
}

}  // namespace dynreg::ident
