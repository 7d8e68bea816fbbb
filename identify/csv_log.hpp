#pragma once
// Logged joint data from CSV, as controllers write it, with errors that point at the offending cell.
//
// Format: fields separated by commas (spaces around a field are ignored); lines starting with '#'
// and blank lines are skipped; the last line may lack its newline. Two layouts:
//   * with a header line of column names (the default): columns t, q1..qn, optionally qd1..qdn,
//     qdd1..qddn, and tau1..taun or motor currents i1..in (SI units), or other names through
//     the column map (`--columns q1=pos_0,...`);
//   * without a header (every column the map names is a 1-based index or range,
//     `--columns t=1,q=2-7,qd=8-13,i=14-19`, a range filling q1..qn): every line is a sample, the
//     file's width the field count most of its lines have.
// Only the lines in `CsvOptions::lines` are read (`--rows A-B`, the file's 1-based line numbers).
// Every data field must be a finite decimal number; a mapped value must be one an arm can produce
// (PlausibleRange below). A row that breaks either is corrupted: a DataError
// "file:line:column: what is wrong" (column = character, 1-based) by default, or, with
// skip_bad_rows (`--skip-bad-rows`), left out and reported (CsvTable::skipped, JointLog::skipped).
// The time must increase (a DataError naming the line either way); its step may jitter: the
// preparation (log_preparation.hpp) resamples and splits at gaps.
#include <Eigen/Dense>

#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dynreg::ident {

class DataError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A row left out of a log with skip_bad_rows, and why (the message it would have failed with).
struct SkippedRow {
  int line;
  std::string what;
};

struct CsvOptions {
  bool header = true;        // false: no header line; columns are named "1", "2", ... (1-based)
  int first_line = 1;        // the file's lines read: first_line..last_line (1-based, inclusive)
  int last_line = 0;         // 0: to the end
  bool skip_bad_rows = false;
};

struct CsvTable {
  std::string file;
  bool has_header = true;
  std::vector<std::string> names;
  std::vector<int> name_columns;          // character column of each header name (headerless: 1)
  std::vector<std::vector<double>> rows;  // rows[r][c]
  std::vector<int> lines;                 // source line of each row
  std::vector<std::vector<int>> columns;  // character column of each field of each row
  std::vector<SkippedRow> skipped;        // with skip_bad_rows: corrupted rows left out
  int header_line = 0;                    // 0 without a header
};
CsvTable read_csv(const std::string& path, const CsvOptions& options = {});
// The same from a stream or from text already read, `file_label` naming it in messages.
CsvTable read_csv(std::istream& in, const std::string& file_label, const CsvOptions& options = {});
CsvTable read_csv_text(const std::string& text, const std::string& file_label, const CsvOptions& options = {});

// Where each logical column (t, q1, tau3, ...) is read from: `--columns q1=pos_0,...` (a header
// name), `q1=2` (a 1-based index) or `q=2-7` (a range for q1..qn).
using ColumnMap = std::map<std::string, std::string>;
// Parses "q1=pos_0,tau1=effort_0" or "t=1,q=2-7"; DataError on a malformed entry.
ColumnMap parse_column_map(const std::string& text);
// Whether every entry of the map is an index or a range: the file then has no header line.
bool map_by_index(const ColumnMap& map);
// "A-B" (1-based, inclusive) as a pair; DataError naming `what` if it is not one.
std::pair<int, int> parse_line_range(const std::string& text, const std::string& what);

// The values a mapped column may hold; beyond them a row is corrupted (no arm produces them).
struct PlausibleRange {
  double position = 1e3;      // |q|, rad or m
  double velocity = 1e3;      // |qd|, rad/s or m/s
  double acceleration = 1e5;  // |qdd|
  double torque = 1e6;        // |tau|, N m or N
  double current = 1e4;       // |i|, A
};

struct JointLog {
  std::string file;
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd, tau;  // samples x n; qd, qdd empty when not logged
  int last_line = 0;                // of the last sample in the file (0: a log not read from a file)
  std::vector<int> lines;           // source line of each sample (empty: a log not read from a file)
  std::vector<SkippedRow> skipped;  // corrupted rows left out (skip_bad_rows)
  double dt() const { return (t[t.size() - 1] - t[0]) / static_cast<double>(t.size() - 1); }
};

// The rule for the time column of a trajectory or a prepared log: increasing, with a constant step
// within 1 % of the mean. The first sample that breaks it, and what is wrong, or nothing.
struct SamplingFault {
  Eigen::Index sample;  // 1..S-1
  bool irregular;       // true: an irregular step; false: t[sample] <= t[sample - 1]
  std::string what;
};
std::optional<SamplingFault> sampling_fault(const Eigen::VectorXd& t);
// Only the order: the first sample whose time does not increase, or nothing (jitter is fine).
std::optional<SamplingFault> time_order_fault(const Eigen::VectorXd& t);

// current_gain[j] > 0: joint j's torque is current_gain[j] * i<j+1> when no tau<j+1> column is
// logged (gear ratio times torque constant, from the robot file's drive data or --drive-gains).
JointLog read_joint_log(const std::string& path, int dof, const ColumnMap& map, const std::vector<double>& current_gain,
                        const CsvOptions& options = {});
// The same from a table already read (read_csv, read_csv_text); rows whose mapped values leave
// `range` fail, or are skipped with skip_bad_rows (added to the table's own skipped rows).
JointLog joint_log(const CsvTable& table, int dof, const ColumnMap& map, const std::vector<double>& current_gain,
                   bool skip_bad_rows = false, const PlausibleRange& range = {});

}  // namespace dynreg::ident
