#pragma once
// `dynreg observe` and dynreg.observe(): the momentum observer (runtime/control/
// momentum_observer.hpp) run over a joint log as it comes, per-joint thresholds calibrated on
// collision-free logs, and the collisions it detects. Shared by the CLI and the Python package.
//
// The log is read as identify reads it (columns, rows, corrupted rows, currents times drive
// gains) but neither trimmed nor resampled: the observer takes any sample spacing, and the rest
// at a log's ends is where a held pose is judged. A step longer than gap_steps median steps
// restarts the observer after it. Without logged velocities q̇ is the central difference of q.
//
// Rules, stated once here:
//   threshold_j = margin × max |r_j| over the calibration logs (default margin 2: on the real UR10e's
//   held poses, 1.2 flagged two of five free logs under leave-one-out, 2 none; docs/real_ur10e.md);
//   a sample is a collision when |r_j| > threshold_j for some joint j;
//   a detection is a run of collision samples, runs less than merge_gap apart being one; its
//   `joints` are those (1-based) above their threshold in it.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "csv_log.hpp"
#include "robot_model.hpp"

namespace dynreg::observe_files {

struct ObserveSettings {
  std::vector<double> gain{20.0};  // K [1/s]: one value for every joint, or one per joint
  double margin = 2.0;
  double merge_gap = 0.1;  // s
  double gap_steps = 3;
};

// The residual of one log.
struct Residual {
  std::string file;
  Eigen::VectorXd t;
  Eigen::MatrixXd r;  // samples x n [N m or N]
  int restarts = 0;   // observer restarts after gaps
  bool velocities_logged = true;
  std::vector<ident::SkippedRow> skipped;
};

struct Detection {
  double start = 0, end = 0;  // s, the log's time
  std::vector<int> joints;    // 1-based
};

// The observer over `log` with the model's base parameters `pi`. ident::DataError (naming the
// file) if K dt > 1 somewhere or the observer meets a non-finite value.
Residual observe_log(const RobotModel& model, const Eigen::VectorXd& pi, const ident::JointLog& log, const ObserveSettings& s);
Eigen::VectorXd calibrated_thresholds(const std::vector<Residual>& collision_free, double margin);
// Per sample: 1 where some |r_j| > thresholds_j (all 0 without thresholds).
std::vector<int> collisions(const Residual& r, const std::optional<Eigen::VectorXd>& thresholds);
std::vector<Detection> detections(const Residual& r, const Eigen::VectorXd& thresholds, double merge_gap);
Eigen::VectorXd residual_rms(const Residual& r);

// residual.csv: t, r1..rn, collision.
std::string residual_csv(const Residual& r, const std::vector<int>& collision);
// residual.json: "log_file", "samples", "gain", "restarts", "velocities_logged", "thresholds" (null
// without calibration), "margin", "calibration_logs" [{"file", "samples", "residual_max"}],
// "detections" [{"start", "end", "joints"}], "collision_samples", "residual_rms", "residual_max".
std::string residual_json(const Residual& r, const std::optional<Eigen::VectorXd>& thresholds,
                          const std::vector<Residual>& calibration, const ObserveSettings& s);

// The JSON file beside a CSV: the same stem, ".json".
std::string json_beside(const std::string& csv_path);

// What `dynreg observe` and dynreg.observe() do with their logs: the observer over each, with the
// robot file's base parameters, and the thresholds of the collision-free ones.
struct ObserveRun {
  Residual residual;                        // of the judged log
  std::vector<Residual> calibration;        // of the collision-free logs
  std::optional<Eigen::VectorXd> thresholds;  // when there are collision-free logs
  std::vector<int> collision;               // per sample of the judged log
};
// "" or why `s.gain` does not fit n joints (one value, or one per joint).
std::string gain_count_fault(const ObserveSettings& s, int n);
ObserveRun observe(const RobotModel& model, const ident::JointLog& data, const std::vector<ident::JointLog>& collision_free,
                   const ObserveSettings& s);
// residual.csv at `csv_path` and residual.json beside it, together or not at all.
void write_observe_outputs(const std::string& csv_path, const ObserveRun& run, const ObserveSettings& s);

}  // namespace dynreg::observe_files
