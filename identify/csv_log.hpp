#pragma once
// Logged joint data from CSV, with errors that point at the offending cell.
//
// Format: one header line of column names, then one line per sample, fields separated by commas
// (spaces around a field are ignored); lines starting with '#' and blank lines are skipped. Every
// data field must be a finite decimal number. Columns by default: t, q1..qn, optionally qd1..qdn,
// qdd1..qddn, and tau1..taun or motor currents i1..in (SI units). The time must increase with a
// constant step (within 1 %); the log is a regular sampling, as the filters assume.
// Errors: DataError "file:line:column: what is wrong" (column = character, 1-based).
#include <Eigen/Dense>

#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dynreg::ident {

class DataError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::string file;
  std::vector<std::string> names;
  std::vector<int> name_columns;          // character column of each header name
  std::vector<std::vector<double>> rows;  // rows[r][c]
  std::vector<int> lines;                 // source line of each row
  std::vector<std::vector<int>> columns;  // character column of each field of each row
  int header_line = 0;
};
CsvTable read_csv(const std::string& path);
// The same from a stream or from text already read, `file_label` naming it in messages.
CsvTable read_csv(std::istream& in, const std::string& file_label);
CsvTable read_csv_text(const std::string& text, const std::string& file_label);

// Where each logical column (t, q1, tau3, ...) is read from: `--columns q1=pos_0,...`.
using ColumnMap = std::map<std::string, std::string>;
// Parses "q1=pos_0,tau1=effort_0"; DataError on a malformed entry.
ColumnMap parse_column_map(const std::string& text);

struct JointLog {
  std::string file;
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd, tau;  // samples x n; qd, qdd empty when not logged
  int last_line = 0;  // of the last sample in the file (0: a log not read from a file)
  double dt() const { return (t[t.size() - 1] - t[0]) / static_cast<double>(t.size() - 1); }
};

// The rule for the time column: increasing, with a constant step within 1 % of the mean. The
// first sample that breaks it, and what is wrong, or nothing.
struct SamplingFault {
  Eigen::Index sample;  // 1..S-1
  bool irregular;       // true: an irregular step; false: t[sample] <= t[sample - 1]
  std::string what;
};
std::optional<SamplingFault> sampling_fault(const Eigen::VectorXd& t);

// current_gain[j] > 0: joint j's torque is current_gain[j] * i<j+1> when no tau<j+1> column is
// logged (gear ratio times torque constant, from the robot file's drive data).
JointLog read_joint_log(const std::string& path, int dof, const ColumnMap& map,
                        const std::vector<double>& current_gain);
// The same from a table already read (read_csv, read_csv_text).
JointLog joint_log(const CsvTable& table, int dof, const ColumnMap& map, const std::vector<double>& current_gain);

}  // namespace dynreg::ident
