#include "csv_log.hpp"

#include "input_error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace dynreg::ident {

namespace {

// "file:line:column: what" (line, column left out when 0): the message of a refusal or a skipped row.
std::string located(const std::string& file, int line, int column, const std::string& what) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (column > 0) where += ":" + std::to_string(column);
  return where + ": " + what;
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& what) {
  throw DataError(located(file, line, column, what));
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

std::string g(double v) { return number_text(v, 10); }

std::string quoted(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

}  // namespace

CsvTable read_csv(const std::string& path, const CsvOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  return read_csv(in, path, opt);
}

CsvTable read_csv_text(const std::string& text, const std::string& file_label, const CsvOptions& opt) {
  std::istringstream in(text);
  return read_csv(in, file_label, opt);
}

namespace {

struct Line {
  int number;
  std::vector<Field> fields;
};

// The field count of most lines (the smaller on a tie): a headerless file's width, which corrupted
// rows at its start must not decide.
size_t usual_width(const std::vector<Line>& lines) {
  std::map<size_t, int> count;
  for (const auto& l : lines) ++count[l.fields.size()];
  size_t best = 0;
  int most = 0;
  for (const auto& [w, c] : count)
    if (c > most) best = w, most = c;
  return best;
}

bool is_number(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

void read_header(CsvTable& t, const Line& l) {
  t.header_line = l.number;
  if (std::all_of(l.fields.begin(), l.fields.end(), [](const Field& f) { return is_number(f.text); }))
    fail(t.file, l.number, 1,
         "the first line is numbers, not a header of column names: a log without a header needs --columns by index "
         "(e.g. t=1,q=2-7,tau=8-13)");
  for (const auto& f : l.fields) {
    if (f.text.empty()) fail(t.file, l.number, f.column, "empty column name in the header");
    if (std::find(t.names.begin(), t.names.end(), f.text) != t.names.end())
      fail(t.file, l.number, f.column, "duplicate column " + quoted(f.text));
    t.names.push_back(f.text);
    t.name_columns.push_back(f.column);
  }
}

// A data row's numbers, or what is wrong with it (the message and its column).
struct RowFault {
  int column;
  std::string what;
};
std::optional<RowFault> parse_row(const CsvTable& t, const Line& l, std::vector<double>& row, std::vector<int>& cols) {
  const std::string width_source = t.has_header ? "the header (line " + std::to_string(t.header_line) + ") names " +
                                                      std::to_string(t.names.size()) + " columns"
                                                : "most lines of the file have " + std::to_string(t.names.size());
  if (l.fields.size() != t.names.size()) return RowFault{0, std::to_string(l.fields.size()) + " fields, but " + width_source};
  row.clear(), cols.clear();
  for (size_t c = 0; c < l.fields.size(); ++c) {
    const Field& f = l.fields[c];
    const std::string label = t.has_header ? "column '" + t.names[c] + "'" : "column " + t.names[c];
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(f.text.c_str(), &end);
    if (f.text.empty() || *end != '\0') return RowFault{f.column, label + ": not a number: " + quoted(f.text)};
    if (!std::isfinite(v) || errno == ERANGE) return RowFault{f.column, label + ": not a finite number: " + quoted(f.text)};
    row.push_back(v);
    cols.push_back(f.column);
  }
  return std::nullopt;
}

}  // namespace

CsvTable read_csv(std::istream& in, const std::string& path, const CsvOptions& opt) {
  CsvTable t;
  t.file = path;
  t.has_header = opt.header;
  std::vector<Line> lines;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno < opt.first_line || (opt.last_line > 0 && lineno > opt.last_line)) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    lines.push_back({lineno, split(line)});
  }
  if (in.bad()) fail(path, lineno, 0, "read error");
  const std::string selected = opt.first_line > 1 || opt.last_line > 0
                                   ? " in lines " + std::to_string(opt.first_line) + "-" + (opt.last_line > 0 ? std::to_string(opt.last_line) : "")
                                   : "";
  if (lines.empty()) fail(path, 0, 0, std::string(opt.header ? "empty file: no header line" : "empty file: no samples") + selected);
  size_t first_data = 0;
  if (opt.header) {
    read_header(t, lines.front());
    first_data = 1;
  } else {
    const size_t w = usual_width(lines);
    for (size_t c = 1; c <= w; ++c) t.names.push_back(std::to_string(c)), t.name_columns.push_back(1);
  }
  std::vector<double> row;
  std::vector<int> cols;
  for (size_t k = first_data; k < lines.size(); ++k) {
    if (const auto f = parse_row(t, lines[k], row, cols)) {
      if (!opt.skip_bad_rows) fail(path, lines[k].number, f->column, f->what);
      t.skipped.push_back({lines[k].number, located(path, lines[k].number, f->column, f->what)});
      continue;
    }
    t.rows.push_back(row);
    t.lines.push_back(lines[k].number);
    t.columns.push_back(cols);
  }
  return t;
}

namespace {

// "7" -> (7, 7), "2-7" -> (2, 7); nothing if the text is neither (then it is a header name).
std::optional<std::pair<int, int>> index_or_range(const std::string& v) {
  const auto digits = [](const std::string& x) {
    return !x.empty() && x.size() < 9 && std::all_of(x.begin(), x.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const size_t dash = v.find('-');
  if (dash == std::string::npos) return digits(v) ? std::optional<std::pair<int, int>>({std::stoi(v), std::stoi(v)}) : std::nullopt;
  const std::string a = v.substr(0, dash), b = v.substr(dash + 1);
  if (!digits(a) || !digits(b)) return std::nullopt;
  return std::pair<int, int>{std::stoi(a), std::stoi(b)};
}

// The quantities a log has one column of per joint (q1..qn, ...), as --columns and headers name them.
const std::vector<std::string> joint_quantities = {"q", "qd", "qdd", "tau", "i"};

// "qd12" -> ("qd", 12); ("t", 0) for a name without a joint number.
std::pair<std::string, int> split_joint(const std::string& name) {
  size_t k = name.size();
  while (k > 0 && name[k - 1] >= '0' && name[k - 1] <= '9') --k;
  if (k == name.size() || k == 0 || name.size() - k > 6) return {name, 0};
  return {name.substr(0, k), std::stoi(name.substr(k))};
}

}  // namespace

ColumnMap parse_column_map(const std::string& text) {
  ColumnMap m;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw DataError("--columns: '" + item + "' is not NAME=COLUMN (e.g. q1=pos_0, t=1 or q=2-7)");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    // The logical names: t, a quantity of every joint (q, qd, qdd, tau, i) or one joint's (q1, tau3).
    const auto [prefix, joint] = split_joint(key);
    const bool numbered = std::isdigit(static_cast<unsigned char>(key.back())) != 0;
    const bool known = key == "t" || (std::find(joint_quantities.begin(), joint_quantities.end(), prefix) != joint_quantities.end() &&
                                      !(numbered && joint == 0));  // q0: joints count from 1
    if (!known) {
      std::vector<std::string> names = {"t"};
      for (const auto& qn : joint_quantities) names.push_back(qn), names.push_back(qn + (joint > 0 ? std::to_string(joint) : "1"));
      const std::string near = closest_name(key, names);
      throw DataError("--columns: '" + item + "': '" + key + "' is not a column name dynreg reads (t, q, qd, qdd, tau, i, or one joint's: q1, tau3, ...)" +
                      (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    if (!index_or_range(value) && std::isdigit(static_cast<unsigned char>(value[0])))
      throw DataError("--columns: '" + item + "': '" + value + "' is neither a column index (" + key + "=2), a range (" + key +
                      "=2-7) nor a header name");
    if (const auto r = index_or_range(value)) {
      if (r->first < 1 || r->second < r->first)
        throw DataError("--columns: '" + item + "': columns are numbered from 1, a range A-B has A <= B");
      if (r->first != r->second && split_joint(key).second != 0)
        throw DataError("--columns: '" + item + "': a range fills q1..qn of a quantity (e.g. " + split_joint(key).first + "=" +
                        value + "), not the one column " + key);
    }
    if (m.count(key)) throw DataError("--columns: '" + key + "' is mapped twice");
    m[key] = value;
  }
  return m;
}

bool map_by_index(const ColumnMap& map) {
  return !map.empty() && std::all_of(map.begin(), map.end(), [](const auto& kv) { return index_or_range(kv.second).has_value(); });
}

std::pair<int, int> parse_line_range(const std::string& text, const std::string& what) {
  const auto r = index_or_range(text);
  if (!r || r->first < 1 || r->second < r->first || text.find('-') == std::string::npos)
    throw DataError(what + ": '" + text + "' is not a range of lines A-B (1-based, A <= B)");
  return *r;
}

namespace {

// Index of the logical column `name` (through the map), or -1 when absent.
int find_column(const CsvTable& t, const ColumnMap& map, const std::string& name) {
  const int width = static_cast<int>(t.names.size());
  const auto in_file = [&](int c, const std::string& entry) {
    if (c > width)
      throw DataError(t.file + ": --columns " + entry + ": column " + std::to_string(c) + ", but the file has " + std::to_string(width) +
                      " columns");
    return c - 1;
  };
  if (auto it = map.find(name); it != map.end()) {
    if (const auto r = index_or_range(it->second)) return in_file(r->first, name + "=" + it->second);
    auto pos = std::find(t.names.begin(), t.names.end(), it->second);
    return t.has_header && pos != t.names.end() ? static_cast<int>(pos - t.names.begin()) : -1;
  }
  const auto [prefix, j] = split_joint(name);
  if (auto it = map.find(prefix); j > 0 && it != map.end()) {
    const auto r = index_or_range(it->second);
    if (!r)
      throw DataError("--columns: " + prefix + "=" + it->second + ": a quantity of every joint takes a range of columns (" + prefix +
                      "=2-7) or one entry a joint (" + prefix + "1=" + it->second + ")");
    return j <= r->second - r->first + 1 ? in_file(r->first + j - 1, prefix + "=" + it->second) : -1;
  }
  if (!t.has_header) return -1;
  auto pos = std::find(t.names.begin(), t.names.end(), name);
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
  if (!t.has_header)
    fail(t.file, 0, 0, "missing column " + col + why + ": the log has no header, so --columns must give it by index (e.g. t=1,q=2-7,tau=8-13)");
  fail(t.file, t.header_line, 1, "missing column " + col + why + "; the header has: " + header_list(t));
}

// The columns of prefix1..prefixn; empty if none of them is there, an error if only some are or a
// range gives another count than n.
std::vector<int> block_columns(const CsvTable& t, const ColumnMap& map, const std::string& prefix, int n, bool required,
                               const std::string& why) {
  if (auto it = map.find(prefix); it != map.end())
    if (const auto r = index_or_range(it->second); r && r->second - r->first + 1 != n)
      throw DataError("--columns: " + prefix + "=" + it->second + " is " + std::to_string(r->second - r->first + 1) +
                      " column(s), but the robot has " + std::to_string(n) + " joints");
  std::vector<int> idx;
  int found = 0;
  for (int j = 1; j <= n; ++j) {
    idx.push_back(find_column(t, map, prefix + std::to_string(j)));
    found += idx.back() >= 0;
  }
  if (found == 0 && !required) return {};
  for (int j = 0; j < n; ++j)
    if (idx[static_cast<size_t>(j)] < 0) missing(t, map, prefix + std::to_string(j + 1), why);
  return idx;
}

// A logged quantity: its columns, the limit a value may reach and its name for the message.
struct Quantity {
  std::vector<int> columns;
  double limit;
  const char* what;
};

std::string column_label(const CsvTable& t, int c) {
  return t.has_header ? "column '" + t.names[static_cast<size_t>(c)] + "'" : "column " + t.names[static_cast<size_t>(c)];
}

Eigen::MatrixXd gather(const CsvTable& t, const std::vector<int>& columns, const std::vector<size_t>& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns.size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t j = 0; j < columns.size(); ++j)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = t.rows[rows[r]][static_cast<size_t>(columns[j])];
  return m;
}

}  // namespace

namespace {
SamplingFault not_increasing(Eigen::Index r, double before, double at) {
  return {r, false, "time does not increase: t = " + g(at) + " after " + g(before)};
}
}  // namespace

std::optional<SamplingFault> time_order_fault(const Eigen::VectorXd& t) {
  for (Eigen::Index r = 1; r < t.size(); ++r)
    if (!(t[r] > t[r - 1])) return not_increasing(r, t[r - 1], t[r]);
  return std::nullopt;
}

std::optional<SamplingFault> sampling_fault(const Eigen::VectorXd& t) {
  const Eigen::Index S = t.size();
  if (S < 2) return std::nullopt;
  const double step = (t[S - 1] - t[0]) / static_cast<double>(S - 1);
  for (Eigen::Index r = 1; r < S; ++r) {
    const double a = t[r - 1], b = t[r];
    if (!(b > a)) return not_increasing(r, a, b);
    if (std::abs((b - a) - step) > 0.01 * step)
      return SamplingFault{r, true, "irregular sampling: step " + g(b - a) + " s, the log's mean step is " + g(step) +
                                        " s (resample the log to a constant step)"};
  }
  return std::nullopt;
}

JointLog read_joint_log(const std::string& path, int n, const ColumnMap& map, const std::vector<double>& current_gain,
                        const CsvOptions& options) {
  return joint_log(read_csv(path, options), n, map, current_gain, options.skip_bad_rows);
}

JointLog joint_log(const CsvTable& t, int n, const ColumnMap& map, const std::vector<double>& current_gain, bool skip_bad_rows,
                   const PlausibleRange& range) {
  JointLog log;
  log.file = t.file;
  log.skipped = t.skipped;
  const int tc = find_column(t, map, "t");
  if (tc < 0) missing(t, map, "t", " (time, s)");
  // A header naming a joint the robot does not have: most often the log of another arm. (The
  // first joints of a longer arm's log, as in the paper's SMART-3, are read by naming them with
  // --columns; an explicit map is taken as it is.)
  if (map.empty() && t.has_header)
    for (const std::string& prefix : joint_quantities) {
      const std::string extra = prefix + std::to_string(n + 1);
      if (find_column(t, map, extra) >= 0)
        fail(t.file, t.header_line, 1,
             "column '" + extra + "': the log has joints beyond the robot file's " + std::to_string(n) +
                 " (a log of another arm?); to read joints 1.." + std::to_string(n) + " of it, name their columns with --columns");
    }
  std::vector<Quantity> qs = {{block_columns(t, map, "q", n, true, " (joint positions)"), range.position, "joint position"},
                              {block_columns(t, map, "qd", n, false, ""), range.velocity, "joint velocity"},
                              {block_columns(t, map, "qdd", n, false, ""), range.acceleration, "joint acceleration"},
                              {block_columns(t, map, "tau", n, false, " (joint torques)"), range.torque, "joint torque"}};
  const bool currents = qs[3].columns.empty();
  if (currents) {
    const bool gains = current_gain.size() == static_cast<size_t>(n) &&
                       std::all_of(current_gain.begin(), current_gain.end(), [](double x) { return x > 0; });
    if (!gains) missing(t, map, "tau1", " (joint torques; or motor currents i1.. with drive data in the robot file or --drive-gains)");
    qs[3] = {block_columns(t, map, "i", n, true, " (motor currents)"), range.current, "motor current"};
  }
  // Rows with a value no arm produces: corrupted (e.g. a field of another record spliced in).
  std::vector<size_t> kept;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::optional<std::string> bad;
    int bad_column = 0;
    for (const Quantity& qty : qs)
      for (int c : qty.columns)
        if (!bad && std::abs(t.rows[r][static_cast<size_t>(c)]) > qty.limit) {
          bad = column_label(t, c) + ": " + g(t.rows[r][static_cast<size_t>(c)]) + " is not a " + qty.what + " an arm produces (|value| > " +
                g(qty.limit) + ")";
          bad_column = t.columns[r][static_cast<size_t>(c)];
        }
    if (!bad) {
      kept.push_back(r);
      continue;
    }
    if (!skip_bad_rows) fail(t.file, t.lines[r], bad_column, *bad);
    log.skipped.push_back({t.lines[r], located(t.file, t.lines[r], bad_column, *bad)});
  }
  std::sort(log.skipped.begin(), log.skipped.end(), [](const SkippedRow& a, const SkippedRow& b) { return a.line < b.line; });
  log.q = gather(t, qs[0].columns, kept);
  if (!qs[1].columns.empty()) log.qd = gather(t, qs[1].columns, kept);
  if (!qs[2].columns.empty()) log.qdd = gather(t, qs[2].columns, kept);
  log.tau = gather(t, qs[3].columns, kept);
  if (currents)
    for (int j = 0; j < n; ++j) {
      const double gain = current_gain[static_cast<size_t>(j)];
      log.tau.col(j) *= gain;
      // A finite current can overflow once scaled (1e308 A times a gain of 2): report the cell.
      for (Eigen::Index r = 0; r < log.tau.rows(); ++r)
        if (!std::isfinite(log.tau(r, j))) {
          const size_t row = kept[static_cast<size_t>(r)], c = static_cast<size_t>(qs[3].columns[static_cast<size_t>(j)]);
          fail(t.file, t.lines[row], t.columns[row][c],
               column_label(t, static_cast<int>(c)) + ": the current times the drive gain " + g(gain) + " is not a finite torque");
        }
    }
  if (kept.size() < 2) fail(t.file, kept.empty() ? t.header_line : t.lines[kept[0]], 0, "too few samples: " + std::to_string(kept.size()));
  log.t.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t r = 0; r < kept.size(); ++r) {
    log.t[static_cast<Eigen::Index>(r)] = t.rows[kept[r]][static_cast<size_t>(tc)];
    log.lines.push_back(t.lines[kept[r]]);
  }
  if (const auto f = time_order_fault(log.t)) {
    const size_t r = kept[static_cast<size_t>(f->sample)];
    fail(t.file, t.lines[r], t.columns[r][static_cast<size_t>(tc)],
         f->what + " (line " + std::to_string(log.lines[static_cast<size_t>(f->sample) - 1]) + ")");
  }
  log.last_line = log.lines.back();
  return log;
}

}  // namespace dynreg::ident
