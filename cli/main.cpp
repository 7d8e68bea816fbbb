// dynreg: the command line. generate | info | convert | abi | excite | simulate | identify |
// identify-payload | observe | --help.
#include "emit_abi.hpp"
#include "identify_cli.hpp"
#include "pipeline.hpp"
#include "robot_file_writer.hpp"
#include "made_directories.hpp"
#include "write.hpp"

#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

using namespace dynreg::gen;
using dynreg::InputError;

namespace {

const char* const exit_codes = "Exit codes: 0 success, 1 bad robot file or data file, 2 bad usage, 3 cannot write output.\n";

const std::string usage = std::string(
    "dynreg " DYNREG_VERSION " - robot description -> verified, optimized dynamics code\n"
    "\n"
    "Usage:\n"
    "  dynreg generate ROBOT.yaml -o DIR [--naive] [--suffix S]\n"
    "  dynreg generate ARM.urdf -o DIR [--base LINK] [--tip LINK] [--naive] [--suffix S]\n"
    "      Derive kinematics, dynamics, the Slotine-Li regressor and the base parameters, and\n"
    "      write DIR/<robot>.h (C ABI), DIR/<robot>.cpp and DIR/<robot>.hpp (Eigen layer).\n"
    "      --naive: print regressor and regressor_id as expanded expressions (no CSE, no Horner,\n"
    "      sin/cos inline), for measuring what the optimizer gains; --suffix S: append S to every symbol name.\n"
    "  dynreg info ROBOT.yaml | ARM.urdf [--base LINK] [--tip LINK]\n"
    "      Print DOF, base parameters with their definitions, joint limits, the decimals taken as\n"
    "      exact values, operation counts and timings.\n"
    "  dynreg convert ARM.urdf -o ROBOT.yaml [--base LINK] [--tip LINK]\n"
    "      Write the robot file (general joint frames) of the URDF's chain from LINK --base (default:\n"
    "      the root) to --tip (default: the end of the only chain), fixed joints merged exactly.\n"
    "  dynreg abi --c-header | --python-bindings | --python-stubs TEMPLATE | --readme [-o FILE]\n"
    "      Print what comes from the C ABI table: the struct of every generated robot, the Python\n"
    "      method table or stubs, README's ABI block.\n"
    "  dynreg excite ROBOT.yaml -o TRAJ.csv [--duration T] [--harmonics K] [--base-frequency F]\n"
    "                [--rate HZ] [--evaluations N] [--seed S] [--method slsqp|cobyla]\n"
    "      Design a Fourier excitation trajectory (start and end at rest, within the joints'\n"
    "      limits) with a small condition number of the stacked base regressor W; write t, q, qd,\n"
    "      qdd. slsqp: exact gradients of a smooth bound on cond(W) (through the generated\n"
    "      regressor tangent); cobyla: derivative-free. Defaults: K = 5, F = 0.1 Hz, T = 1/F,\n"
    "      1000 Hz, 3000 evaluations, slsqp.\n"
    "  dynreg simulate ROBOT.yaml --trajectory TRAJ.csv -o LOG.csv [--torque-noise S[,S..]]\n"
    "                  [--encoder-bits B] [--seed S]\n"
    "      Track TRAJ.csv with the robot file's nominal parameters (computed torque, RK4) and log\n"
    "      t, q (quantized to 2 pi / 2^B, default B = 18) and tau (+ Gaussian noise, N m).\n"
    "  dynreg identify ROBOT.yaml --data LOG.csv [--validate LOG2.csv] -o RESULT.json\n"
    "                  [--columns q1=pos_0,... | t=1,q=2-7,i=14-19] [--rows A-B] [--rate HZ]\n"
    "                  [--skip-bad-rows] [--no-trim] [--drive-gains g1,...] [--cutoff HZ]\n"
    "                  [--reversal-velocity V] [--robot-out FILE] [--plot FILE.png]\n"
    "                  [--loaded LOADED.csv --payload-mass M --calibrate-drive-gains]\n"
    "      Least-squares estimate of the base parameters with standard deviations, and a\n"
    "      physically consistent estimate; writes RESULT.json, an identified robot file\n"
    "      (default RESULT.yaml) and measured vs predicted torque (default RESULT.png).\n"
    "      Real logs as they come: headerless (columns by 1-based index), jittered stamps\n"
    "      resampled, gaps split, rest at the ends trimmed, bad rows refused or skipped.\n"
    "      --calibrate-drive-gains: the drive gains from LOG.csv (unloaded) and LOADED.csv\n"
    "      (a payload of M kg), with sigma, in RESULT.json (drive_gains).\n"
    "  dynreg identify-payload ROBOT.yaml --data LOADED.csv [--unloaded UNLOADED.csv] -o PAYLOAD.json\n"
    "                  [--mass M] [--robot-out FILE] [the log options of identify]\n"
    "      The payload's ten inertial parameters in the last link's frame with sigma, and a\n"
    "      physically consistent estimate (mass, com, inertia about the COM); ROBOT.yaml is the\n"
    "      arm (nominal or identified). --unloaded: the arm's rigid body from the pair, friction\n"
    "      and offsets per log. --robot-out: the robot file with the payload in the last link.\n"
    "  dynreg observe ROBOT.yaml --data LOG.csv -o RESIDUAL.csv [--calibrate FREE1.csv,FREE2.csv,...]\n"
    "                 [--gain K | K1,...,Kn] [--margin M] [--columns ...] [--rows A-B]\n"
    "                 [--skip-bad-rows] [--drive-gains g1,...]\n"
    "      The momentum observer (B, g, C^T qd and friction of ROBOT.yaml, nominal or identified)\n"
    "      over the log as it comes (not trimmed, not resampled; restarted after gaps): writes t,\n"
    "      r1..rn and collision, and RESIDUAL.json beside it (thresholds, detections,\n"
    "      residual_rms). --calibrate: thresholds M x max |r_j| on collision-free logs (M = 2);\n"
    "      K = 20 1/s (K dt <= 1 is required).\n"
    "  dynreg --help | --version | CMD --help\n"
    "\n") + exit_codes;

// Prints "still running" lines on stderr for any step that takes more than a second.
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)), start_(std::chrono::steady_clock::now()) {
    th_ = std::thread([this] {
      std::unique_lock<std::mutex> lk(mu_);
      while (!cv_.wait_for(lk, std::chrono::seconds(1), [this] { return done_; }))
        std::fprintf(stderr, "dynreg: %s ... %.0f s\n", what_.c_str(), seconds());
    });
  }
  ~Progress() { finish(); }
  double finish() {
    {
      std::lock_guard<std::mutex> lk(mu_);
      done_ = true;
    }
    cv_.notify_all();
    if (th_.joinable()) th_.join();
    return seconds();
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  std::thread th_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false;
};

// Runs the pipeline with a "still running" reporter on stderr for each stage.
PipelineResult run(const std::string& file, const ChainSelection& chain, const EmitOptions& opt) {
  std::unique_ptr<Progress> pr;
  PipelineResult p = run_pipeline(file, chain, opt, [&](const char* what) {
    if (what) pr = std::make_unique<Progress>(what);
    else pr.reset();
  });
  for (const auto& w : p.desc.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  return p;
}

// The joint limits of the robot file (or URDF), one line per joint that has any.
void print_limits(const Model& m) {
  bool any = false;
  for (int j = 0; j < m.n; ++j) {
    const auto& l = m.desc.joints[j].limits;
    if (!l) continue;
    if (!any) fmt::print("joint limits (SI: rad or m, /s, /s^2, N m or N):\n");
    any = true;
    std::string s;
    if (l->position_min) s += fmt::format("  position [{}, {}]", *l->position_min, *l->position_max);
    if (l->velocity) s += fmt::format("  velocity {}", *l->velocity);
    if (l->acceleration) s += fmt::format("  acceleration {}", *l->acceleration);
    if (l->effort) s += fmt::format("  effort {}", *l->effort);
    fmt::print("  {:>2} {}:{}\n", j + 1, m.desc.joints[j].name, s);
  }
}

int info(const std::string& file, const ChainSelection& chain) {
  PipelineResult p = run(file, chain, EmitOptions{});
  const Model& m = p.model;
  fmt::print("robot: {} ({})\n", m.name, file);
  if (!p.desc.chain_base.empty()) fmt::print("chain: link '{}' to link '{}'\n", p.desc.chain_base, p.desc.chain_tip);
  fmt::print("DOF: {}\nstandard parameters: {}\nbase parameters: {} ({})\n", m.n, m.N(), p.base.p(),
             p.base.declared ? "declared set, verified" : "automatic");
  for (int i = 0; i < p.base.p(); ++i)
    fmt::print("  {:>6} = {}\n", p.base.names[i], linear_combination_text(m, p.base.P, i));
  if (!p.base.unidentifiable.empty()) {
    fmt::print("no effect on the dynamics:");
    for (int j : p.base.unidentifiable) fmt::print(" {}", m.theta_names[j]);
    fmt::print("\n");
  }
  print_limits(m);
  if (!p.desc.snaps.empty()) {
    fmt::print("decimals taken as exact values (angles within 1e-9 rad of a multiple of pi/2, axis components within\n"
               "1e-12 of 0 or +-1):\n");
    for (const auto& s : p.desc.snaps) fmt::print("  {}\n", s);
  }
  fmt::print("operation counts (before -> after optimization):\n");
  fmt::print("  {:<28} {:>7} {:>7} {:>6}   {:>7} {:>7} {:>6}\n", "function", "mul", "add", "calls", "mul", "add", "calls");
  for (const auto& s : p.code.stats)
    fmt::print("  {:<28} {:>7} {:>7} {:>6} ->{:>7} {:>7} {:>6}\n", s.name, s.before.mul, s.before.add, s.before.calls,
               s.after.mul, s.after.add, s.after.calls);
  for (const auto& f : p.functions) {
    if (f.body == abi::Body::mass_matrix_solve)
      fmt::print("  {:<28} composed: mass_matrix + nonlinear_effects + L D L^T and two solves (n = {})\n", f.name, m.n);
    if (f.body == abi::Body::forward_dynamics_derivatives)
      fmt::print("  {:<28} composed: forward_dynamics + inverse_dynamics_derivatives + 3n solves (n = {})\n", f.name, m.n);
  }
  for (const auto& f : p.functions)
    if (!f.absent.empty()) fmt::print("not emitted: {}_{} ({})\n", m.name, f.name, f.absent);
  if (p.base.decision == BaseParameters::Decision::modular)
    fmt::print("base parameters decided exactly over F_p for two primes ({} random states each), verified on a third\n",
               p.base.samples);
  else
    fmt::print("base parameters decided in exact algebraic arithmetic on {} random rational states\n", p.base.samples);
  fmt::print("time: parse+model {:.3f} s, derive {:.3f} s, reduce {:.3f} s, optimize {:.3f} s, emit {:.3f} s, total {:.3f} s\n",
             p.seconds_parse, p.seconds_derive, p.seconds_reduce, p.seconds_optimize, p.seconds_emit, p.seconds_total());
  return 0;
}

// Writes `path` whole (write_files: a temporary renamed into place); exit code 3 if it cannot.
int write_one_file(const std::string& path, const std::string& text) {
  try {
    write_files(dynreg::directory_of(path), {GeneratedFile{path.substr(path.find_last_of('/') + 1), text}});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: %s\n", e.what());
    return 3;
  }
  return 0;
}

// dynreg convert: the URDF's chain as a robot file, written only when the whole file reads.
int convert(const std::string& file, const ChainSelection& chain, const std::string& out) {
  if (!is_urdf_file(file)) {
    std::fprintf(stderr, "dynreg: 'convert' reads a URDF file (ARM.urdf), got '%s'\n", file.c_str());
    return 2;
  }
  RobotDescription d = parse_robot_file(file, chain);
  build_model(d);  // the checks of the model stage, before anything is written
  for (const auto& w : d.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  std::string command = "dynreg convert " + file.substr(file.find_last_of('/') + 1);
  if (!chain.base.empty()) command += " --base " + chain.base;
  if (!chain.tip.empty()) command += " --tip " + chain.tip;
  return write_one_file(out, robot_file_text(d, command));
}

// dynreg abi: a text printed from the ABI table, to stdout or (-o) a file written whole.
int abi_command(const std::vector<std::string>& args) {
  std::string what, stub_template, out;
  for (size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "-o" && i + 1 < args.size()) out = args[++i];
    else if (args[i] == "--python-stubs" && i + 1 < args.size()) what = args[i], stub_template = args[++i];
    else if (what.empty() && (args[i] == "--c-header" || args[i] == "--python-bindings" || args[i] == "--readme")) what = args[i];
    else {
      std::fprintf(stderr, "dynreg: abi: unexpected argument '%s'\n", args[i].c_str());
      what.clear();
      break;
    }
  }
  if (what.empty()) {
    std::fputs("dynreg: usage: dynreg abi --c-header | --python-bindings | --python-stubs TEMPLATE | --readme [-o FILE]\n", stderr);
    return 2;
  }
  std::string text;
  if (what == "--c-header") text = robot_model_header();
  else if (what == "--python-bindings") text = python_bindings();
  else if (what == "--readme") text = readme_abi_block();
  else {
    std::ifstream in(stub_template, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "dynreg: abi: cannot read %s\n", stub_template.c_str());
      return 1;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      text = python_stubs(ss.str());
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "dynreg: abi: %s: %s\n", stub_template.c_str(), e.what());
      return 1;
    }
  }
  if (out.empty()) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  return write_one_file(out, text);
}

// The paragraphs of `usage` that describe `cmd` (each starts with "  dynreg <cmd> "; generate
// has two), or "" for a command usage does not name.
std::string command_usage(const std::string& cmd) {
  const std::string& text = usage;
  const std::string head = "  dynreg " + cmd + " ";
  std::string out;
  bool in = false;
  for (size_t at = 0; at < text.size();) {
    const size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (line.rfind("  dynreg ", 0) == 0) in = line.rfind(head, 0) == 0;
    else if (line.empty() || line.rfind("  ", 0) != 0) in = false;
    if (in) out += line + "\n";
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return out;
}

bool asks_for_help(const std::vector<std::string>& args) {
  for (size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    const std::string topic = args.size() > 1 ? command_usage(args[1]) : "";  // dynreg help CMD
    std::fputs((topic.empty() ? usage : "Usage:\n" + topic + "\n" + exit_codes).c_str(), args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (const std::string topic = asks_for_help(args) ? command_usage(args[0]) : ""; !topic.empty()) {  // dynreg CMD --help
    std::fputs(("Usage:\n" + topic + "\n" + exit_codes).c_str(), stdout);
    return 0;
  }
  if (args[0] == "--version") {
    std::puts("dynreg " DYNREG_VERSION);
    return 0;
  }
  try {
    if (args[0] == "abi") return abi_command(args);
    if (args[0] == "excite") return dynreg::cli::excite_command(args);
    if (args[0] == "simulate") return dynreg::cli::simulate_command(args);
    if (args[0] == "identify") return dynreg::cli::identify_command(args);
    if (args[0] == "identify-payload") return dynreg::cli::identify_payload_command(args);
    if (args[0] == "observe") return dynreg::cli::observe_command(args);
    if (args[0] == "info" || args[0] == "generate" || args[0] == "convert") {
      const std::string& cmd = args[0];
      std::string file, out;
      ChainSelection chain;
      EmitOptions opt;
      for (size_t i = 1; i < args.size(); ++i) {
        const bool valued = (args[i] == "-o" && cmd != "info") || args[i] == "--base" || args[i] == "--tip" ||
                            (args[i] == "--suffix" && cmd == "generate");
        if (valued && i + 1 >= args.size()) {
          std::fprintf(stderr, "dynreg: option '%s' needs a value\n", args[i].c_str());
          return 2;
        }
        if (args[i] == "-o" && cmd != "info") out = args[++i];
        else if (args[i] == "--base") chain.base = args[++i];
        else if (args[i] == "--tip") chain.tip = args[++i];
        else if (args[i] == "--naive" && cmd == "generate") opt.print = Print::naive;
        else if (args[i] == "--suffix" && cmd == "generate") opt.name_suffix = args[++i];
        else if (!args[i].empty() && args[i][0] == '-') {
          std::fprintf(stderr, "dynreg: unknown option '%s' for '%s' (try dynreg %s --help)\n", args[i].c_str(), cmd.c_str(),
                       cmd.c_str());
          return 2;
        } else if (file.empty()) file = args[i];
        else {
          std::fprintf(stderr, "dynreg: '%s' takes one robot file, got also '%s'\n", cmd.c_str(), args[i].c_str());
          return 2;
        }
      }
      if (cmd == "info") {
        if (file.empty()) {
          std::fputs("dynreg: 'info' takes one robot file\n", stderr);
          return 2;
        }
        return info(file, chain);
      }
      if (file.empty() || out.empty()) {
        std::fputs(cmd == "generate" ? "dynreg: usage: dynreg generate ROBOT.yaml -o DIR\n"
                                     : "dynreg: usage: dynreg convert ARM.urdf -o ROBOT.yaml\n",
                   stderr);
        return 2;
      }
      if (cmd == "convert") return convert(file, chain, out);
      PipelineResult p = run(file, chain, opt);
      try {
        write_files(out, p.code.files);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "dynreg: %s\n", e.what());
        return 3;
      }
      return 0;
    }
    std::fprintf(stderr, "dynreg: unknown command '%s' (try --help)\n", args[0].c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg: internal error: %s\n", e.what());
    return 1;
  }
}
