// CSV logs (csv_log.hpp): the column mapping and motor currents (torque = gain x current), read
// back against the values written here; the error paths are the bad-log corpus (test_cli.cpp).
#include "csv_log.hpp"
#include "log_preparation.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <algorithm>
#include <cmath>
#include <fstream>

using namespace dynreg::ident;

namespace {
std::string write_log(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "dynreg-test-csv";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("csv: motor currents become torques through the drive gains; mapped column names", "[identify]") {
  std::string text = "# a comment line\ntime_s, pos_a, pos_b, cur_a, cur_b\n";
  for (int k = 0; k < 5; ++k)
    text += std::to_string(0.01 * k) + ", " + std::to_string(0.1 * k) + ", " + std::to_string(-0.2 * k) + ", " +
            std::to_string(1.0 + k) + ", " + std::to_string(2.0 - k) + "\n";
  const std::string path = write_log("currents.csv", text);
  const ColumnMap map = parse_column_map("t=time_s,q1=pos_a,q2=pos_b,i1=cur_a,i2=cur_b");
  const JointLog log = read_joint_log(path, 2, map, {5.0, 0.5});
  REQUIRE(log.t.size() == 5);
  CHECK(log.dt() == Approx(0.01));
  CHECK(log.q(3, 0) == Approx(0.3));
  CHECK(log.q(3, 1) == Approx(-0.6));
  CHECK(log.tau(2, 0) == Approx(5.0 * 3.0));
  CHECK(log.tau(2, 1) == Approx(0.5 * 0.0).margin(1e-12));
  CHECK(log.qd.size() == 0);
  CHECK(log.last_line == 7);
  // Without drive data the currents cannot be used: the missing torque column is named.
  CHECK_THROWS_WITH(read_joint_log(path, 2, map, {}), Catch::Contains("missing column 'tau1'"));
  CHECK_THROWS_AS(parse_column_map("q1pos_a"), DataError);
}

TEST_CASE("csv: a headerless log by column index and range; rows by line; corrupted rows skipped and reported", "[identify]") {
  // Lines: 1 corrupted (3 fields), 2..7 samples, 8 an absurd current, 9 a sample; no final newline.
  std::string text = "9,9,9\n";
  for (int k = 0; k < 6; ++k)
    text += std::to_string(0.01 * k) + "," + std::to_string(0.1 * k) + "," + std::to_string(-0.2 * k) + ",7," + std::to_string(1.0 + k) +
            "," + std::to_string(2.0 - k) + "\n";
  text += "0.06,0.6,-1.2,7,1e9,0\n0.07,0.7,-1.4,7,8,-5";
  const ColumnMap map = parse_column_map("t=1,q=2-3,i=5-6");
  CHECK(map_by_index(map));
  CHECK_FALSE(map_by_index(parse_column_map("t=1,q1=pos")));
  CsvOptions opt;
  opt.header = false;
  CHECK_THROWS_WITH(joint_log(read_csv_text(text, "log.csv", opt), 2, map, {5.0, 0.5}),
                    "log.csv:1: 3 fields, but most lines of the file have 6");
  opt.skip_bad_rows = true;
  const CsvTable table = read_csv_text(text, "log.csv", opt);
  const JointLog log = joint_log(table, 2, map, {5.0, 0.5}, true);
  REQUIRE(log.t.size() == 7);
  CHECK(log.lines == std::vector<int>{2, 3, 4, 5, 6, 7, 9});
  CHECK(log.q(6, 1) == Approx(-1.4));
  CHECK(log.tau(6, 0) == Approx(5.0 * 8));
  REQUIRE(log.skipped.size() == 2);
  CHECK(log.skipped[0].line == 1);
  CHECK(log.skipped[1].what == "log.csv:8:17: column 5: 1000000000 is not a motor current an arm produces (|value| > 10000)");
  // --rows 3-5: only those lines are read (line 1's fault is outside them).
  CsvOptions rows;
  rows.header = false, rows.first_line = 3, rows.last_line = 5;
  CHECK(joint_log(read_csv_text(text, "log.csv", rows), 2, map, {5.0, 0.5}).lines == std::vector<int>{3, 4, 5});
  // Map errors name the entry.
  CHECK_THROWS_WITH(joint_log(table, 3, map, {1, 1, 1}, true), "--columns: q=2-3 is 2 column(s), but the robot has 3 joints");
  CHECK_THROWS_WITH(joint_log(table, 2, parse_column_map("t=1,q=2-3,i=6-7"), {1, 1}, true),
                    "log.csv: --columns i=6-7: column 7, but the file has 6 columns");
  CHECK_THROWS_WITH(parse_column_map("q1=2-3"), Catch::Contains("a range fills q1..qn of a quantity (e.g. q=2-3)"));
  CHECK_THROWS_WITH(parse_line_range("7", "--rows"), "--rows: '7' is not a range of lines A-B (1-based, A <= B)");
}

TEST_CASE("resampling: cubic Lagrange reproduces cubics on jittered nodes; gaps split, rest trimmed", "[identify]") {
  // Nodes every 10 ms +- 3 ms; x(t) = 1 - 2t + 3t^2 - 4t^3 is interpolated exactly.
  std::vector<double> tv;
  for (double t = 0; t < 1.0; t += 0.010 + 0.003 * std::sin(37.0 * t)) tv.push_back(t);
  const Eigen::VectorXd t = Eigen::Map<Eigen::VectorXd>(tv.data(), static_cast<Eigen::Index>(tv.size()));
  const auto f = [](double x) { return 1 - 2 * x + 3 * x * x - 4 * x * x * x; };
  Eigen::MatrixXd x(t.size(), 1);
  for (Eigen::Index k = 0; k < t.size(); ++k) x(k, 0) = f(t[k]);
  Eigen::VectorXd at = Eigen::VectorXd::LinSpaced(97, t[0], t[t.size() - 1]);
  const Eigen::MatrixXd y = resample_cubic(t, x, at);
  for (Eigen::Index k = 0; k < at.size(); ++k) CHECK(y(k, 0) == Approx(f(at[k])).margin(1e-12));

  // A log: 0.5 s at rest, motion, a 50 ms gap, motion, 0.5 s at rest.
  JointLog log;
  log.file = "log";
  std::vector<double> times;
  for (int k = 0; k <= 300; ++k)
    if (k < 150 || k > 154) times.push_back(0.01 * k + (k % 2 ? 0.002 : 0.0));
  const Eigen::Index S = static_cast<Eigen::Index>(times.size());
  log.t = Eigen::Map<Eigen::VectorXd>(times.data(), S);
  log.q.resize(S, 1), log.tau.resize(S, 1);
  for (Eigen::Index k = 0; k < S; ++k) {
    const double tk = std::clamp(log.t[k], 0.5, 2.5);
    log.q(k, 0) = std::sin(3 * (tk - 0.5)), log.tau(k, 0) = tk;
    log.lines.push_back(static_cast<int>(k) + 1);
  }
  PreparationSettings st;
  st.trim_margin = 0.1;
  const PreparedLog p = prepare_log(log, st);
  REQUIRE(p.segments.size() == 2);
  REQUIRE(p.report.gaps.size() == 1);
  CHECK(p.report.gaps[0].first == 151);  // the line after the gap
  REQUIRE(p.report.trimmed_begin);
  REQUIRE(p.report.trimmed_end);
  CHECK(p.report.trimmed_begin->first == 1);
  CHECK(log.t[p.report.trimmed_begin->last - 1] == Approx(0.4).margin(0.011));  // motion from 0.5 s, 0.1 s kept (lines 1-based)
  CHECK(p.report.resampled);
  CHECK(p.report.rate == Approx(100).epsilon(0.25));
  for (const JointLog& seg : p.segments) CHECK_FALSE(sampling_fault(seg.t).has_value());
}
