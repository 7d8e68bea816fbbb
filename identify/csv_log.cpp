#include "csv_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace dynreg::ident {

namespace {

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& what) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (column > 0) where += ":" + std::to_string(column);
  throw DataError(where + ": " + what);
}

struct Field {
  std::string text;
  int column;  // 1-based character column of the field's first non-blank character
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  size_t start = 0;
  while (true) {
    size_t end = line.find(',', start);
    std::string f = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
    size_t b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
    out.push_back({b == std::string::npos ? "" : f.substr(b, e - b + 1),
                   static_cast<int>(start + (b == std::string::npos ? 0 : b)) + 1});
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string quoted(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

}  // namespace

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  return read_csv(in, path);
}

CsvTable read_csv_text(const std::string& text, const std::string& file_label) {
  std::istringstream in(text);
  return read_csv(in, file_label);
}

CsvTable read_csv(std::istream& in, const std::string& path) {
  CsvTable t;
  t.file = path;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<Field> fields = split(line);
    if (t.names.empty()) {
      t.header_line = lineno;
      for (const auto& f : fields) {
        if (f.text.empty()) fail(path, lineno, f.column, "empty column name in the header");
        if (std::find(t.names.begin(), t.names.end(), f.text) != t.names.end())
          fail(path, lineno, f.column, "duplicate column " + quoted(f.text));
        t.names.push_back(f.text);
        t.name_columns.push_back(f.column);
      }
      continue;
    }
    if (fields.size() != t.names.size())
      fail(path, lineno, 0, std::to_string(fields.size()) + " fields, but the header (line " + std::to_string(t.header_line) +
                                ") names " + std::to_string(t.names.size()) + " columns");
    std::vector<double> row;
    std::vector<int> cols;
    for (size_t c = 0; c < fields.size(); ++c) {
      const Field& f = fields[c];
      char* end = nullptr;
      errno = 0;
      double v = std::strtod(f.text.c_str(), &end);
      if (f.text.empty() || *end != '\0')
        fail(path, lineno, f.column, "column '" + t.names[c] + "': not a number: " + quoted(f.text));
      if (!std::isfinite(v) || errno == ERANGE)
        fail(path, lineno, f.column, "column '" + t.names[c] + "': not a finite number: " + quoted(f.text));
      row.push_back(v);
      cols.push_back(f.column);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(lineno);
    t.columns.push_back(std::move(cols));
  }
  if (in.bad()) fail(path, lineno, 0, "read error");
  if (t.names.empty()) fail(path, 0, 0, "empty file: no header line");
  return t;
}

ColumnMap parse_column_map(const std::string& text) {
  ColumnMap m;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw DataError("--columns: '" + item + "' is not NAME=COLUMN (e.g. q1=pos_0)");
    m[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return m;
}

namespace {

// Index of the logical column `name` (through the map), or -1 when absent.
int find_column(const CsvTable& t, const ColumnMap& map, const std::string& name) {
  auto it = map.find(name);
  const std::string& col = it == map.end() ? name : it->second;
  auto pos = std::find(t.names.begin(), t.names.end(), col);
  return pos == t.names.end() ? -1 : static_cast<int>(pos - t.names.begin());
}

std::string header_list(const CsvTable& t) {
  std::string s;
  for (const auto& n : t.names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

[[noreturn]] void missing(const CsvTable& t, const ColumnMap& map, const std::string& name, const std::string& why) {
  auto it = map.find(name);
  std::string col = it == map.end() ? "'" + name + "'" : "'" + it->second + "' (for " + name + ")";
  fail(t.file, t.header_line, 1, "missing column " + col + why + "; the header has: " + header_list(t));
}

// The samples x n block of columns prefix1..prefixn; empty if none of them is there, an error if
// only some are.
Eigen::MatrixXd block(const CsvTable& t, const ColumnMap& map, const std::string& prefix, int n, bool required,
                      const std::string& why) {
  std::vector<int> idx;
  int found = 0;
  for (int j = 1; j <= n; ++j) {
    idx.push_back(find_column(t, map, prefix + std::to_string(j)));
    found += idx.back() >= 0;
  }
  if (found == 0 && !required) return {};
  for (int j = 0; j < n; ++j)
    if (idx[static_cast<size_t>(j)] < 0) missing(t, map, prefix + std::to_string(j + 1), why);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.rows.size()), n);
  for (size_t r = 0; r < t.rows.size(); ++r)
    for (int j = 0; j < n; ++j) m(static_cast<Eigen::Index>(r), j) = t.rows[r][static_cast<size_t>(idx[static_cast<size_t>(j)])];
  return m;
}

void check_time(const CsvTable& t, int tc) {
  if (t.rows.size() < 2) fail(t.file, t.rows.empty() ? t.header_line : t.lines[0], 0, "too few samples: " + std::to_string(t.rows.size()));
  Eigen::VectorXd time(static_cast<Eigen::Index>(t.rows.size()));
  for (size_t r = 0; r < t.rows.size(); ++r) time[static_cast<Eigen::Index>(r)] = t.rows[r][static_cast<size_t>(tc)];
  if (const auto f = sampling_fault(time)) {
    const size_t r = static_cast<size_t>(f->sample);
    fail(t.file, t.lines[r], t.columns[r][static_cast<size_t>(tc)],
         f->what + (f->irregular ? "" : " (line " + std::to_string(t.lines[r - 1]) + ")"));
  }
}

}  // namespace

std::optional<SamplingFault> sampling_fault(const Eigen::VectorXd& t) {
  const Eigen::Index S = t.size();
  if (S < 2) return std::nullopt;
  const double step = (t[S - 1] - t[0]) / static_cast<double>(S - 1);
  for (Eigen::Index r = 1; r < S; ++r) {
    const double a = t[r - 1], b = t[r];
    if (!(b > a)) return SamplingFault{r, false, "time does not increase: t = " + g(b) + " after " + g(a)};
    if (std::abs((b - a) - step) > 0.01 * step)
      return SamplingFault{r, true, "irregular sampling: step " + g(b - a) + " s, the log's mean step is " + g(step) +
                                        " s (resample the log to a constant step)"};
  }
  return std::nullopt;
}

JointLog read_joint_log(const std::string& path, int n, const ColumnMap& map, const std::vector<double>& current_gain) {
  return joint_log(read_csv(path), n, map, current_gain);
}

JointLog joint_log(const CsvTable& t, int n, const ColumnMap& map, const std::vector<double>& current_gain) {
  JointLog log;
  log.file = t.file;
  const int tc = find_column(t, map, "t");
  if (tc < 0) missing(t, map, "t", " (time, s)");
  log.q = block(t, map, "q", n, true, " (joint positions)");
  log.qd = block(t, map, "qd", n, false, "");
  log.qdd = block(t, map, "qdd", n, false, "");
  log.tau = block(t, map, "tau", n, false, " (joint torques)");
  if (log.tau.size() == 0) {
    bool currents = current_gain.size() == static_cast<size_t>(n) &&
                    std::all_of(current_gain.begin(), current_gain.end(), [](double g) { return g > 0; });
    if (!currents) missing(t, map, "tau1", " (joint torques; or motor currents i1.. with drive data in the robot file)");
    Eigen::MatrixXd cur = block(t, map, "i", n, true, " (motor currents)");
    for (int j = 0; j < n; ++j) {
      const double gain = current_gain[static_cast<size_t>(j)];
      cur.col(j) *= gain;
      // A finite current can overflow once scaled (1e308 A times a gain of 2): report the cell.
      for (Eigen::Index r = 0; r < cur.rows(); ++r)
        if (!std::isfinite(cur(r, j))) {
          const std::string name = "i" + std::to_string(j + 1);
          const size_t row = static_cast<size_t>(r), c = static_cast<size_t>(find_column(t, map, name));
          fail(t.file, t.lines[row], t.columns[row][c],
               "column '" + t.names[c] + "': the current times the drive gain " + g(gain) + " is not a finite torque");
        }
    }
    log.tau = cur;
  }
  check_time(t, tc);
  log.t.resize(static_cast<Eigen::Index>(t.rows.size()));
  for (size_t r = 0; r < t.rows.size(); ++r) log.t[static_cast<Eigen::Index>(r)] = t.rows[r][static_cast<size_t>(tc)];
  log.last_line = t.lines.back();
  return log;
}

}  // namespace dynreg::ident
