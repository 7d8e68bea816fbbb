// The identification commands through the real `dynreg` binary: the chain excite -> simulate ->
// identify -> generate on the SMART-3, and the bad-log corpus tests/bad-logs/ (README there).
#include "cli_run.hpp"
#include "robot_loader.hpp"
#include "smart3/smart3.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using cli_test::Json;
using cli_test::Run;
using cli_test::run_dynreg;

namespace {

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> s;
  for (const auto& e : fs::directory_iterator(dir)) s.insert(e.path().filename().string());
  return s;
}

}  // namespace

TEST_CASE("excite -> simulate -> identify -> generate on the SMART-3", "[identify][cli]") {
  const fs::path work = fs::path(DYNREG_TEST_SCRATCH) / "chain";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string robot = DYNREG_SOURCE_DIR "/examples/identify/smart3.yaml";
  const std::string small = " --harmonics 3 --base-frequency 0.25 --duration 8 --evaluations 300 --rate 500";
  Run r = run_dynreg("excite " + robot + " -o traj.csv" + small, work);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("condition number of W: ", 0) == 0);
  CHECK(r.out.find("(slsqp, ") != std::string::npos);  // the default method
  REQUIRE(run_dynreg("excite " + robot + " -o valid.csv --seed 9 --method cobyla" + small, work).exit_code == 0);
  const Run bad = run_dynreg("excite " + robot + " -o bad.csv --method bfgs" + small, work);
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--method must be slsqp (gradient-based, the default) or cobyla (derivative-free), got 'bfgs'") !=
        std::string::npos);
  CHECK(!fs::exists(work / "bad.csv"));
  CHECK(dynreg::test::file_text(work / "traj.csv").rfind("t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n", 0) == 0);
  REQUIRE(run_dynreg("simulate " + robot + " --trajectory traj.csv -o log.csv --torque-noise 0.2", work).exit_code == 0);
  REQUIRE(run_dynreg("simulate " + robot + " --trajectory valid.csv -o log2.csv --torque-noise 0.2 --seed 3", work).exit_code == 0);
  r = run_dynreg("identify " + robot + " --data log.csv --validate log2.csv -o result.json", work);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);

  const Json j = Json::parse(dynreg::test::file_text(work / "result.json"));
  const std::vector<std::string> names = j.strings("base_parameter_names");
  REQUIRE(names.size() == static_cast<size_t>(smart3_NUM_BASE_PARAMS));
  for (int i = 0; i < smart3_NUM_BASE_PARAMS; ++i) CHECK(names[static_cast<size_t>(i)] == smart3_base_parameter_names[i]);
  for (const char* key : {"base_parameters", "std_dev", "relative_std_dev_percent"})
    CHECK(j.numbers(key).size() == static_cast<size_t>(smart3_NUM_BASE_PARAMS));
  CHECK(j.numbers("rms_identification").size() == 3);
  CHECK(j.numbers("rms_validation").size() == 3);
  CHECK(j.numbers("condition_number").size() == 1);
  const std::vector<double> theta = j.numbers("consistent_standard_parameters");
  REQUIRE(theta.size() == static_cast<size_t>(smart3_NUM_STD_PARAMS));
  // The estimate is near the truth the simulation used (the robot file's nominal parameters).
  std::vector<double> truth(smart3_NUM_STD_PARAMS), pi_true(smart3_NUM_BASE_PARAMS);
  smart3_nominal_standard_parameters(truth.data());
  smart3_base_parameters(truth.data(), pi_true.data());
  const std::vector<double> pi_hat = j.numbers("base_parameters"), sd = j.numbers("std_dev");
  for (int i = 0; i < smart3_NUM_BASE_PARAMS; ++i) CHECK(std::abs(pi_hat[static_cast<size_t>(i)] - pi_true[static_cast<size_t>(i)]) < 5 * sd[static_cast<size_t>(i)]);

  // The identified robot file: accepted by the generator, and its nominal parameters (the
  // inertial blocks written back) are the consistent estimate.
  CHECK(run_dynreg("generate result.yaml -o generated", work).exit_code == 0);
  CHECK(fs::exists(work / "generated" / "smart3.h"));
  const auto lr = dynreg::loader::load_robot((work / "result.yaml").string(), {std::string(DYNREG_TEST_CACHE), ""});
  std::vector<double> th2(static_cast<size_t>(lr.num_std()));
  lr.model().nominal_standard_parameters(th2.data());
  for (size_t k = 0; k < th2.size(); ++k) CHECK(th2[k] == Approx(theta[k]).margin(1e-9).epsilon(1e-9));
  CHECK(dynreg::test::file_text(work / "result.png").substr(0, 8) == std::string("\x89PNG\r\n\x1a\n"));
}

// A controller's log, made from a simulation at 1 kHz: stamps every 10 ms +- 3 ms (the samples the
// simulation has at those times, so the values are true to their stamps), a gap of 80 ms in the
// middle, two corrupted rows at the start (a short row, an absurd position), no header, no final
// newline. Refused by default naming the first bad line; with --skip-bad-rows read, resampled,
// split at the gap and identified near the simulation's truth.
TEST_CASE("a real-looking log: no header, jitter, a gap, corrupted rows, no final newline", "[identify][cli]") {
  const fs::path work = fs::path(DYNREG_TEST_SCRATCH) / "real-looking";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string robot = DYNREG_SOURCE_DIR "/examples/identify/smart3.yaml";
  const std::string small = " --harmonics 3 --base-frequency 0.25 --duration 8 --evaluations 300 --rate 1000";
  REQUIRE(run_dynreg("excite " + robot + " -o traj.csv" + small, work).exit_code == 0);
  REQUIRE(run_dynreg("simulate " + robot + " --trajectory traj.csv -o sim.csv --torque-noise 0.2", work).exit_code == 0);
  std::vector<std::string> rows;
  {
    std::stringstream in(dynreg::test::file_text(work / "sim.csv"));
    std::string line;
    std::getline(in, line);  // the header goes
    while (std::getline(in, line)) rows.push_back(line);
  }
  REQUIRE(rows.size() == 8001);
  std::string log = "0.0,1.5\n";  // corrupted: 2 fields
  log += "0.0,1e30,0,0,0,0,0\n";     // corrupted: no arm is at 1e30 rad
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> jitter(-3, 3);
  int kept = 0;
  for (size_t k = 0; k < rows.size(); k += static_cast<size_t>(10 + jitter(rng))) {
    if (k > 4000 && k < 4080) continue;  // the gap
    log += (kept++ ? "\n" : "") + rows[k];
  }
  std::ofstream(work / "log.csv") << log;  // no final newline

  const std::string cmd = "identify " + robot + " --data log.csv --columns t=1,q=2-4,tau=5-7 -o result.json";
  Run r = run_dynreg(cmd, work);
  CHECK(r.exit_code == 1);
  CHECK(r.err == "log.csv:1: 2 fields, but most lines of the file have 7\n");
  CHECK(!fs::exists(work / "result.json"));

  r = run_dynreg(cmd + " --skip-bad-rows", work);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("log.csv: skipped 2 corrupted row(s), line(s) 1, 2\n") != std::string::npos);
  CHECK(r.out.find("  log.csv:2:5: column 2: 1e+30 is not a joint position an arm produces (|value| > 1000)\n") != std::string::npos);
  CHECK(r.out.find("resampled to 100 Hz by cubic Lagrange (4 nearest samples)") != std::string::npos);
  CHECK(r.out.find(": a new segment (filtered on its own)") != std::string::npos);
  CHECK(r.out.find("log.csv: segment 2 (lines ") != std::string::npos);
  const Json j = Json::parse(dynreg::test::file_text(work / "result.json"));
  CHECK(j.fields.at("segments").find("\"equations\": 0") == std::string::npos);  // both segments used
  CHECK(j.fields.at("velocities").find("\"differentiated\"") != std::string::npos);
  CHECK(j.fields.at("resampling").find("\"resampled\": true") != std::string::npos);
  CHECK(j.fields.at("skipped_rows").find("{\"line\": 2, \"what\": \"log.csv:2:5: column 2: 1e+30") != std::string::npos);
  std::vector<double> truth(smart3_NUM_STD_PARAMS), pi_true(smart3_NUM_BASE_PARAMS);
  smart3_nominal_standard_parameters(truth.data());
  smart3_base_parameters(truth.data(), pi_true.data());
  const std::vector<double> pi_hat = j.numbers("base_parameters"), sd = j.numbers("std_dev");
  for (int i = 0; i < smart3_NUM_BASE_PARAMS; ++i) {
    INFO("pi" << i + 1);
    CHECK(std::abs(pi_hat[static_cast<size_t>(i)] - pi_true[static_cast<size_t>(i)]) < 5 * sd[static_cast<size_t>(i)]);
  }
}

TEST_CASE("an output that cannot be written leaves nothing behind", "[identify][cli]") {
  const fs::path work = fs::path(DYNREG_TEST_SCRATCH) / "blocked";
  fs::remove_all(work);
  fs::create_directories(work / "result.png");  // a directory where the plot goes
  const auto before = listing(work);
  // A log that identifies (with a warning): only the output can fail.
  const Run r = run_dynreg("identify arm.yaml --data 10-poorly-excited.csv -o " + (work / "result.json").string(),
                           DYNREG_SOURCE_DIR "/tests/bad-logs");
  CHECK(r.exit_code == 3);
  CHECK(listing(work) == before);
}

TEST_CASE("outputs into folders that do not exist yet: made, and removed again when the command fails", "[identify][cli]") {
  const fs::path work = fs::path(DYNREG_TEST_SCRATCH) / "new-folders";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string logs = DYNREG_SOURCE_DIR "/tests/bad-logs";
  // identify writes RESULT.json, RESULT.yaml and RESULT.png into a/b/ (made), the plot elsewhere.
  const Run ok = run_dynreg("identify arm.yaml --data 10-poorly-excited.csv -o " + (work / "a/b/result.json").string() + " --plot " +
                                (work / "plots/fit.png").string(),
                            logs);
  CHECK(ok.exit_code == 0);
  CHECK(listing(work / "a/b") == std::set<std::string>{"result.json", "result.yaml"});
  CHECK(listing(work / "plots") == std::set<std::string>{"fit.png"});
  // A bad log: exit 1, and the folders made for the outputs are gone again.
  const Run bad = run_dynreg("identify arm.yaml --data 04-not-a-number.csv -o " + (work / "c/d/result.json").string(), logs);
  CHECK(bad.exit_code == 1);
  CHECK_FALSE(fs::exists(work / "c"));
  // Folders made inside each other for two outputs go too.
  const Run nested = run_dynreg("identify arm.yaml --data 04-not-a-number.csv -o " + (work / "n/result.json").string() + " --plot " +
                                    (work / "n/m/fit.png").string(),
                                logs);
  CHECK(nested.exit_code == 1);
  CHECK_FALSE(fs::exists(work / "n"));
  // A folder that cannot be made (a file in the way): exit 3 before any work, nothing made.
  std::ofstream(work / "plain") << "x";
  const Run blocked = run_dynreg("identify arm.yaml --data 10-poorly-excited.csv -o " + (work / "plain/e/result.json").string(), logs);
  CHECK(blocked.exit_code == 3);
  CHECK(blocked.err.find("plain/e: cannot create output directory: Not a directory") != std::string::npos);
  CHECK(blocked.out.empty());  // refused before the log was read
}

TEST_CASE("every command answers --help with its own usage; an option without its value is bad usage", "[identify][cli]") {
  const fs::path work = fs::path(DYNREG_TEST_SCRATCH);
  for (const std::string cmd : {"generate", "info", "convert", "abi", "excite", "simulate", "identify", "identify-payload", "observe"}) {
    CAPTURE(cmd);
    const Run r = run_dynreg(cmd + " --help", work);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("  dynreg " + cmd + " ") != std::string::npos);
    CHECK(r.out.find("Exit codes:") != std::string::npos);
    // Only this command's paragraphs (identify's help does not describe identify-payload).
    for (const std::string other : {"excite", "observe"})
      if (other != cmd) CHECK(r.out.find("  dynreg " + other + " ") == std::string::npos);
  }
  const Run o = run_dynreg("generate " DYNREG_SOURCE_DIR "/robots/smart3.yaml -o", work);
  CHECK(o.exit_code == 2);
  CHECK(o.err == "dynreg: option '-o' needs a value\n");
  const Run u = run_dynreg("excite " DYNREG_SOURCE_DIR "/robots/smart3.yaml --bogus 1", work);
  CHECK(u.exit_code == 2);
  CHECK(u.err == "dynreg: unknown option '--bogus' for 'excite' (try dynreg excite --help)\n");
}

TEST_CASE("bad-log corpus (tests/bad-logs): exact messages, nothing written", "[identify][cli]") {
  const fs::path dir = DYNREG_SOURCE_DIR "/tests/bad-logs";
  const auto corpus_before = listing(dir);
  int cases = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".expected") continue;
    ++cases;
    const std::string name = e.path().stem().string();
    std::string args = "identify arm.yaml --data " + name + ".csv -o @OUT@/result.json";
    int exit_expected = 1;
    std::stringstream spec(dynreg::test::file_text(dir / (name + ".args")));
    for (std::string line; std::getline(spec, line);) {
      if (line.rfind("args: ", 0) == 0) args = line.substr(6);
      if (line.rfind("exit: ", 0) == 0) exit_expected = std::stoi(line.substr(6));
    }
    const fs::path out = fs::path(DYNREG_TEST_SCRATCH) / "bad-logs" / name;
    fs::remove_all(out);
    fs::create_directories(out);
    for (size_t at; (at = args.find("@OUT@")) != std::string::npos;) args.replace(at, 5, out.string());
    const Run r = run_dynreg(args, dir);
    std::string err;
    std::stringstream lines(r.err);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("dynreg: compiled ", 0) != 0) err += line + "\n";
    INFO("case " << name);
    CHECK(err == dynreg::test::file_text(e.path()));
    CHECK(r.exit_code == exit_expected);
    if (exit_expected == 0)
      CHECK(listing(out) == std::set<std::string>{"result.json", "result.yaml", "result.png"});
    else
      CHECK(listing(out).empty());
  }
  CHECK(cases >= 12);
  CHECK(listing(dir) == corpus_before);
}
