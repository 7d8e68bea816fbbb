#pragma once
// What `dynreg identify` and `dynreg identify-payload` write: result.json, payload.json, the
// torque plot (gnuplot PNG) and the text of an identified robot file. All outputs are staged under temporary names and renamed into place
// together at the end (`StagedOutputs::commit`), so a failure leaves nothing half-written.
#include "identification.hpp"
#include "payload.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dynreg::ident {

// result.json's drive-gain keys (identify --calibrate-drive-gains): "drive_gains",
// "drive_gains_std_dev", "drive_gain_calibration" {"loaded_log", "payload_mass",
// "given_drive_gains", "payload" {mass, com, inertia}, "rms_loaded_with_payload"}.
struct DriveGainSummary {
  std::string loaded_file;
  double payload_mass = 0;
  std::vector<double> given, gains, std_dev;
  const PayloadEstimate* payload = nullptr;
  Eigen::Vector3d reference_offset = Eigen::Vector3d::Zero();  // of the last link (link_inertial)
};

struct ResultSummary {
  std::string robot_file, data_file, validation_file;
  std::vector<std::string> base_names, standard_names;
  const IdentificationResult* result = nullptr;
  const RegressionData* data = nullptr;
  ProcessingSettings processing;
  // How each log was prepared (log_preparation.hpp): result.json's "log" and "validation_log".
  const PreparationReport* data_log = nullptr;
  const PreparationReport* validation_log = nullptr;
  const RegressionData* validation = nullptr;
  const DriveGainSummary* drive_gains = nullptr;  // with --calibrate-drive-gains
};

// A log's preparation as a JSON object ("validation_log"; the identification log's fields are
// result.json's own): "log_file", "samples_read", "skipped_rows" [{"line", "what"}],
// "trimmed" {"begin", "end": [first, last] lines or null}, "resampling" {"original_mean_step",
// "original_median_step", "original_max_step", "resampled", "method", "rate_hz"}, "gaps"
// [{"line", "step"}], "segments" [{"first_line", "last_line", "duration", "equations"}],
// "velocities" ("logged" or "differentiated").
std::string log_json(const PreparationReport& report, const std::vector<int>& segment_equations);
// The same fields without the braces, each further line starting with `indent`.
std::string log_json_fields(const PreparationReport& report, const std::vector<int>& segment_equations, const std::string& indent);

std::string result_json(const ResultSummary& s);

// payload.json (dynreg identify-payload): "mass", "com" and "inertia" {"xx", "yy", "zz", "xy", "xz",
// "yz"} (about the COM, last-frame axes) of the least-squares estimate, "mass_std_dev",
// "com_std_dev", the ten "parameters" with "std_dev" in "parameter_names" order,
// "unidentifiable", "consistent" {mass, com, inertia, "parameters", "distance_sigma"},
// "rms_loaded_without_payload", "rms_loaded_with_payload", "arm", "equations",
// "drive_gain_scale" (when calibrating), "loaded_log" and "unloaded_log" (log_json).
struct PayloadSummary {
  std::string robot_file;
  int link = 0;  // the last link, 1-based
  const PayloadEstimate* estimate = nullptr;
  Eigen::Vector3d reference_offset = Eigen::Vector3d::Zero();  // the last link's inertial reference point in its frame
  bool mass_fixed = false;
  const PreparationReport* loaded_log = nullptr;
  std::vector<int> loaded_equations;
  const PreparationReport* unloaded_log = nullptr;  // null without an unloaded log
  std::vector<int> unloaded_equations;
};
std::string payload_json(const PayloadSummary& s);

// A gnuplot script drawing measured (unfiltered) against predicted (Y pi^) torque per joint of
// `data` into `png`; the data file it reads is written beside it by write_torque_plot.
void write_torque_plot(const std::string& png, const RegressionData& data, const Eigen::VectorXd& pi_hat,
                       const std::string& title, const std::string& gnuplot);

class StagedOutputs {
 public:
  // Writes `content` to a temporary beside `path`; returns the temporary's name.
  std::string stage_text(const std::string& path, const std::string& content);
  // A temporary name beside `path` for a file some other program writes.
  std::string stage_name(const std::string& path);
  void commit();  // renames every temporary into place
  ~StagedOutputs();  // removes the temporaries not committed

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // (temporary, final)
};

// Link inertial data for a robot file from one link's ten standard parameters: mass, centre of
// mass in frame i (c = h/m + o, o: the reference point in frame i) and inertia tensor elements
// about it (parallel-axis theorem), as [Ixx, Iyy, Izz, Ixy, Ixz, Iyz].
struct LinkInertial {
  double mass;
  Eigen::Vector3d com;
  double inertia[6];
};
LinkInertial link_inertial(const double* theta_link, const Eigen::Vector3d& reference_offset);
// An inertia about the COM (xx yy zz xy xz yz) as a robot file's reader accepts it: a consistent
// estimate on the boundary of positive semidefiniteness (a link seen as a rod, say) can, once
// rounded to decimals, have a principal minor of -1e-110 that the reader's exact check refuses,
// or an entry of 1e-106 below its range. Entries below 1e-12 of the largest become 0, and the
// diagonal is raised until the smallest eigenvalue is 1e-12 of the largest: nothing a torque sees.
std::array<double, 6> robot_file_inertia(const double inertia[6]);

}  // namespace dynreg::ident
