// CSV logs (csv_log.hpp): the column mapping and motor currents (torque = gain x current), read
// back against the values written here; the error paths are the bad-log corpus (test_cli.cpp).
#include "csv_log.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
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
