// dynreg-casestudy: runs the case study of section 6 of the paper (cases (a), (b), (c); (d) = (c) from identified parameters) and
// writes per-case CSV time histories, Figures 1-4 (PNG and SVG, via gnuplot) and summary.json
// into the output directory, then prints the summary as a table.
#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <iostream>
#include <string>

#include "case_study.hpp"
#include "outputs.hpp"
#include "robot_registry.hpp"

namespace {

void usage(std::FILE* to) {
  std::fputs(
      "usage: dynreg-casestudy [--out DIR] [--case a|b|c|d|e|all] [--config FILE] [--substeps N] [--quiet]\n"
      "  --out DIR       output directory (default: out)\n"
      "  --case X        which case to run: a, b, c of section 6, d = c started from parameters identified\n"
      "                  without payload, e = c without a force sensor (the momentum observer's\n"
      "                  estimate closes the force loop); all = a, b, c, d, e (default: all)\n"
      "  --config FILE   YAML configuration (default: runtime/casestudy/configs/smart3.yaml, compiled in;\n"
      "                  also puma560.yaml, iiwa.yaml there)\n"
      "  --substeps N    RK4 steps per control period (default from the configuration)\n"
      "  --quiet         no progress report\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dynreg;
  std::string out = "out", which = "all", config;
  std::optional<int> substeps;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "dynreg-casestudy: {} needs a value\n", opt);
        usage(stderr);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out") out = value("--out");
    else if (a == "--case") which = value("--case");
    else if (a == "--config") config = value("--config");
    else if (a == "--substeps") {
      const std::string v = value("--substeps");
      try {
        substeps = std::stoi(v);
      } catch (...) {
        substeps = 0;
      }
      if (*substeps < 1) {
        fmt::print(stderr, "dynreg-casestudy: --substeps needs a positive integer, not '{}'\n", v);
        return 2;
      }
    } else if (a == "--quiet") quiet = true;
    else if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else {
      fmt::print(stderr, "dynreg-casestudy: unknown argument '{}'\n", a);
      usage(stderr);
      return 2;
    }
  }
  std::string cases;
  if (which == "all") cases = "abcde";
  else if (which.size() == 1 && std::string("abcde").find(which) != std::string::npos) cases = which;
  else {
    fmt::print(stderr, "dynreg-casestudy: --case must be a, b, c, d, e or all, not '{}'\n", which);
    return 2;
  }

  try {
    const casestudy::CaseStudyConfig cfg = config.empty() ? casestudy::default_config() : casestudy::load_config(config);
    const control::Manipulator arm(casestudy::robot_model(cfg.robot));
    std::vector<casestudy::CaseResult> results;
    for (char id : cases) {
      casestudy::RunOptions opt;
      opt.substeps = substeps;
      if (!quiet) {
        const bool tty = isatty(fileno(stderr));
        opt.progress = [id, tty](double t, double tf) {
          fmt::print(stderr, "{}case ({}): t = {:5.2f} s of {:.2f} s ({:3.0f}%){}", tty ? "\r" : "", id, t, tf,
                     100.0 * t / tf, tty ? "" : "\n");
          std::fflush(stderr);
        };
      }
      results.push_back(casestudy::run_case(arm, cfg, id, opt));
      const auto& r = results.back();
      if (!quiet) fmt::print(stderr, "  done in {:.2f} s, {}\n", r.run.wall_time_s, control::to_string(r.run.status));
      if (r.run.status != control::RunStatus::Completed) {
        fmt::print(stderr, "case ({}) stopped: {}\n", id, r.run.message);
      }
      for (const auto& e : r.run.events) {
        if (e.kind == control::MonitorEventKind::ContactLost || e.kind == control::MonitorEventKind::ContactRegained) {
          if (!quiet) fmt::print(stderr, "case ({}) t = {:.3f} s: {}\n", id, e.t, e.message);
        }
      }
    }
    casestudy::write_outputs(out, results, cfg);
    fmt::print("{}", casestudy::summary_table(results));
    fmt::print("written to {}: {}\n", out, fmt::join(casestudy::output_files(results), ", "));
    for (const auto& r : results) {
      if (r.run.status != control::RunStatus::Completed) return 3;
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "\ndynreg-casestudy: error: {}\n", e.what());
    return 1;
  }
}
