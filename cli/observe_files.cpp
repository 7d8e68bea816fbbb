#include "observe_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "control/momentum_observer.hpp"
#include "identify_files.hpp"
#include "report.hpp"
#include "json_text.hpp"

namespace dynreg::observe_files {

namespace {

// q̇ by central differences over the (possibly uneven) time stamps, one-sided at the ends.
Eigen::MatrixXd central_differences(const Eigen::VectorXd& t, const Eigen::MatrixXd& q) {
  const Eigen::Index S = q.rows();
  Eigen::MatrixXd qd(S, q.cols());
  for (Eigen::Index k = 0; k < S; ++k) {
    const Eigen::Index a = std::max<Eigen::Index>(k - 1, 0), b = std::min<Eigen::Index>(k + 1, S - 1);
    qd.row(k) = (q.row(b) - q.row(a)) / (t[b] - t[a]);
  }
  return qd;
}

double median_step(const Eigen::VectorXd& t) {
  std::vector<double> d(static_cast<size_t>(t.size() - 1));
  for (Eigen::Index k = 1; k < t.size(); ++k) d[static_cast<size_t>(k - 1)] = t[k] - t[k - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

Residual observe_log(const RobotModel& model, const Eigen::VectorXd& pi, const ident::JointLog& log, const ObserveSettings& s) {
  const int n = model.dof;
  const Eigen::Index S = log.t.size();
  if (S < 2) throw ident::DataError(fmt::format("{}: {} samples: the observer needs at least 2", log.file, S));
  if (const std::string fault = gain_count_fault(s, n); !fault.empty()) throw std::invalid_argument(fault);
  Eigen::VectorXd K(n);
  for (int j = 0; j < n; ++j) K[j] = s.gain[s.gain.size() == 1 ? 0 : static_cast<size_t>(j)];
  Residual out;
  out.file = log.file;
  out.t = log.t;
  out.r.resize(S, n);
  out.skipped = log.skipped;
  out.velocities_logged = log.qd.rows() == S;
  const Eigen::MatrixXd qd = out.velocities_logged ? log.qd : central_differences(log.t, log.q);
  const double gap = s.gap_steps * median_step(log.t);
  control::MomentumObserver obs(model, K, control::TorqueSignal::sampled);
  for (Eigen::Index k = 0; k < S; ++k) {
    if (k > 0 && log.t[k] - log.t[k - 1] > gap) {
      obs.reset();
      ++out.restarts;
    }
    const int line = log.lines.empty() ? 0 : log.lines[static_cast<size_t>(k)];
    try {
      out.r.row(k) = obs.update(log.t[k], log.q.row(k).transpose(), qd.row(k).transpose(), log.tau.row(k).transpose(), pi).transpose();
    } catch (const std::runtime_error& e) {
      throw ident::DataError(line ? fmt::format("{}:{}: {}", log.file, line, e.what()) : fmt::format("{}: {}", log.file, e.what()));
    }
  }
  return out;
}

Eigen::VectorXd calibrated_thresholds(const std::vector<Residual>& free, double margin) {
  if (free.empty()) throw std::invalid_argument("thresholds need at least one collision-free log");
  Eigen::VectorXd m = Eigen::VectorXd::Zero(free.front().r.cols());
  for (const Residual& r : free) m = m.cwiseMax(r.r.cwiseAbs().colwise().maxCoeff().transpose());
  return margin * m;
}

std::vector<int> collisions(const Residual& r, const std::optional<Eigen::VectorXd>& thresholds) {
  std::vector<int> c(static_cast<size_t>(r.t.size()), 0);
  if (!thresholds) return c;
  for (Eigen::Index k = 0; k < r.t.size(); ++k)
    c[static_cast<size_t>(k)] = ((r.r.row(k).transpose().cwiseAbs() - *thresholds).array() > 0).any() ? 1 : 0;
  return c;
}

std::vector<Detection> detections(const Residual& r, const Eigen::VectorXd& thresholds, double merge_gap) {
  std::vector<Detection> out;
  const std::vector<int> c = collisions(r, thresholds);
  for (Eigen::Index k = 0; k < r.t.size(); ++k) {
    if (!c[static_cast<size_t>(k)]) continue;
    if (out.empty() || r.t[k] - out.back().end > merge_gap) out.push_back({r.t[k], r.t[k], {}});
    Detection& d = out.back();
    d.end = r.t[k];
    for (int j = 0; j < r.r.cols(); ++j)
      if (std::abs(r.r(k, j)) > thresholds[j] && std::find(d.joints.begin(), d.joints.end(), j + 1) == d.joints.end())
        d.joints.push_back(j + 1);
  }
  for (Detection& d : out) std::sort(d.joints.begin(), d.joints.end());
  return out;
}

Eigen::VectorXd residual_rms(const Residual& r) {
  return (r.r.array().square().colwise().sum() / static_cast<double>(r.r.rows())).sqrt().transpose();
}

std::string residual_csv(const Residual& r, const std::vector<int>& collision) {
  std::string s = "t";
  for (int j = 1; j <= r.r.cols(); ++j) s += fmt::format(",r{}", j);
  s += ",collision\n";
  for (Eigen::Index k = 0; k < r.t.size(); ++k) {
    s += fmt::format("{:.6f}", r.t[k]);
    for (int j = 0; j < r.r.cols(); ++j) s += fmt::format(",{:.9g}", r.r(k, j));
    s += fmt::format(",{}\n", collision[static_cast<size_t>(k)]);
  }
  return s;
}

std::string residual_json(const Residual& r, const std::optional<Eigen::VectorXd>& thresholds,
                          const std::vector<Residual>& calibration, const ObserveSettings& s) {
  using json::array;
  using json::number;
  std::string j = "{\n  \"log_file\": " + json::string(r.file) + ",\n";
  j += fmt::format("  \"samples\": {},\n  \"gain\": {},\n  \"restarts\": {},\n  \"velocities_logged\": {},\n", r.t.size(),
                   array(s.gain), r.restarts, r.velocities_logged ? "true" : "false");
  j += "  \"thresholds\": " + (thresholds ? array(*thresholds) : std::string("null")) + ",\n";
  j += "  \"margin\": " + number(s.margin) + ",\n  \"calibration_logs\": [";
  for (size_t i = 0; i < calibration.size(); ++i)
    j += fmt::format("{}\n    {{\"file\": {}, \"samples\": {}, \"residual_max\": {}}}", i ? "," : "", json::string(calibration[i].file),
                     calibration[i].t.size(), array(Eigen::VectorXd(calibration[i].r.cwiseAbs().colwise().maxCoeff().transpose())));
  j += calibration.empty() ? "],\n" : "\n  ],\n";
  j += "  \"detections\": [";
  const std::vector<Detection> ds = thresholds ? detections(r, *thresholds, s.merge_gap) : std::vector<Detection>{};
  for (size_t i = 0; i < ds.size(); ++i)
    j += fmt::format("{}\n    {{\"start\": {}, \"end\": {}, \"joints\": {}}}", i ? "," : "", number(ds[i].start), number(ds[i].end),
                     array(ds[i].joints));
  j += ds.empty() ? "],\n" : "\n  ],\n";
  const std::vector<int> c = collisions(r, thresholds);
  j += fmt::format("  \"collision_samples\": {},\n", std::count(c.begin(), c.end(), 1));
  j += "  \"residual_rms\": " + array(residual_rms(r)) + ",\n";
  j += "  \"residual_max\": " + array(Eigen::VectorXd(r.r.cwiseAbs().colwise().maxCoeff().transpose())) + "\n}\n";
  return j;
}

std::string json_beside(const std::string& csv_path) {
  return std::filesystem::path(csv_path).replace_extension(".json").string();
}

std::string gain_count_fault(const ObserveSettings& s, int n) {
  if (s.gain.size() == 1 || s.gain.size() == static_cast<size_t>(n)) return "";
  return fmt::format("gain: {} values for {} joints (give one, or one per joint)", s.gain.size(), n);
}

ObserveRun observe(const RobotModel& model, const ident::JointLog& data, const std::vector<ident::JointLog>& collision_free,
                   const ObserveSettings& s) {
  const Eigen::VectorXd pi = identify_files::nominal_base_parameters(model);  // the robot file's (identified or not)
  ObserveRun run;
  for (const ident::JointLog& log : collision_free) run.calibration.push_back(observe_log(model, pi, log, s));
  run.residual = observe_log(model, pi, data, s);
  if (!run.calibration.empty()) run.thresholds = calibrated_thresholds(run.calibration, s.margin);
  run.collision = collisions(run.residual, run.thresholds);
  return run;
}

void write_observe_outputs(const std::string& csv_path, const ObserveRun& run, const ObserveSettings& s) {
  ident::StagedOutputs staged;
  staged.stage_text(csv_path, residual_csv(run.residual, run.collision));
  staged.stage_text(json_beside(csv_path), residual_json(run.residual, run.thresholds, run.calibration, s));
  staged.commit();
}

}  // namespace dynreg::observe_files
