#pragma once
// What `dynreg identify` writes: result.json, the torque plot (gnuplot PNG) and the text of an
// identified robot file. All outputs are staged under temporary names and renamed into place
// together at the end (`StagedOutputs::commit`), so a failure leaves nothing half-written.
#include "identification.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dynreg::ident {

struct ResultSummary {
  std::string robot_file, data_file, validation_file;
  std::vector<std::string> base_names, standard_names;
  const IdentificationResult* result = nullptr;
  const RegressionData* data = nullptr;
  ProcessingSettings processing;
};

std::string result_json(const ResultSummary& s);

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

}  // namespace dynreg::ident
