#include "outputs.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace dynreg::casestudy {

namespace fs = std::filesystem;

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "null"; }

std::string csv_name(char id) { return fmt::format("case_{}.csv", id); }

const char* kFigures[4] = {"fig1_contact_force", "fig2_xz_path", "fig3_z_error", "fig4_parameter_error"};

// gnuplot single-quoted string.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void write_csv(std::ostream& os, const CaseResult& r) {
  if (r.run.samples.empty()) return;
  const int n = int(r.run.samples.front().step.q.size());
  const int p = int(r.run.samples.front().step.pi_hat.size());
  const bool oriented = r.task == control::TaskKind::PositionOrientation;
  os << "t";
  for (int i = 1; i <= n; ++i) os << ",q" << i;
  for (int i = 1; i <= n; ++i) os << ",qd" << i;
  os << ",x,y,z,x_d,y_d,z_d,f_x,f_y,f_z,f_d_x,f_d_y,f_d_z";
  for (int i = 1; i <= n; ++i) os << ",tau" << i;
  for (int i = 1; i <= p; ++i) os << ",pi_hat" << i;
  os << ",param_error_norm,V";
  if (oriented) os << ",e_o_x,e_o_y,e_o_z,orientation_error_rad";
  // The plane's force (the sensor's reading but for injected faults; in case (e) f above is the
  // observer's estimate) and the momentum observer's estimate.
  os << ",f_true_x,f_true_y,f_true_z,f_hat_x,f_hat_y,f_hat_z";
  os << "\n";
  for (const auto& s : r.run.samples) {
    const auto& st = s.step;
    fmt::memory_buffer b;
    fmt::format_to(std::back_inserter(b), "{:.6f}", st.t);
    auto put = [&b](double v) { fmt::format_to(std::back_inserter(b), ",{:.10g}", v); };
    for (int i = 0; i < n; ++i) put(st.q(i));
    for (int i = 0; i < n; ++i) put(st.qd(i));
    for (int i = 0; i < 3; ++i) put(st.x(i));
    for (int i = 0; i < 3; ++i) put(st.desired.x(i));
    for (int i = 0; i < 3; ++i) put(st.f(i));
    for (int i = 0; i < 3; ++i) put(st.fd(i));
    for (int i = 0; i < n; ++i) put(st.tau(i));
    for (int i = 0; i < p; ++i) put(st.pi_hat(i));
    put(s.param_error_norm);
    put(s.lyapunov.V);
    if (oriented) {
      for (int i = 0; i < 3; ++i) put(st.orientation.e(i));
      put(st.orientation.angle());
    }
    for (int i = 0; i < 3; ++i) put(s.f_true(i));
    for (int i = 0; i < 3; ++i) put(s.f_observer(i));
    b.push_back('\n');
    os.write(b.data(), std::streamsize(b.size()));
  }
}

std::string summary_json(const std::vector<CaseResult>& results, const CaseStudyConfig& cfg) {
  std::string j = "{\n  \"cases\": {";
  for (size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    const Summary& s = r.summary;
    j += fmt::format(
        "{}\n    \"{}\": {{\n"
        "      \"description\": \"{}\",\n"
        "      \"status\": \"{}\",\n"
        "      \"contact_time_s\": {},\n"
        "      \"force_desired_N\": {},\n"
        "      \"force_peak_N\": {},\n"
        "      \"force_final_N\": {},\n"
        "      \"force_rms_error_sliding_N\": {},\n"
        "      \"force_estimate_error_rms_N\": {},\n"
        "      \"z_error_max_sliding_m\": {},\n"
        "      \"z_error_final_m\": {},\n"
        "{}"
        "      \"param_error_norm_initial\": {},\n"
        "      \"param_error_norm_max\": {},\n"
        "      \"param_error_norm_final\": {},\n"
        "      \"wall_time_s\": {},\n"
        "      \"sliding_window_s\": [{}, {}]\n"
        "    }}",
        i ? "," : "", r.id, r.description, control::to_string(r.run.status), num(s.contact_time_s),
        num(s.force_desired_N), num(s.force_peak_N), num(s.force_final_N), num(s.force_rms_error_sliding_N),
        num(s.force_estimate_error_rms_N), num(s.z_error_max_sliding_m), num(s.z_error_final_m),
        r.task == control::TaskKind::PositionOrientation
            ? fmt::format("      \"orientation_error_max_sliding_rad\": {},\n", num(s.orientation_error_max_sliding_rad))
            : std::string(),
        num(s.param_error_norm_initial), num(s.param_error_norm_max),
        num(s.param_error_norm_final), num(s.wall_time_s), num(s.slide_start_s), num(s.slide_end_s));
  }
  const int substeps = results.empty() ? cfg.substeps : results.front().substeps;
  j += fmt::format(
      "\n  }},\n  \"settings\": {{\n"
      "    \"robot\": \"{}\",\n    \"task\": \"{}\",\n    \"configuration\": \"{}\",\n"
      "    \"sampling_time_s\": {},\n    \"rk4_substeps\": {},\n    \"duration_s\": {},\n"
      "    \"lambda1\": {},\n    \"lambda2\": {},\n    \"kD\": {},\n    \"stiffness_estimate\": {},\n"
      "    \"plane_stiffness\": {},\n    \"plane_x0\": [{}, {}, {}],\n    \"gamma_diagonal\": [",
      cfg.robot, control::to_string(cfg.task), cfg.source, num(cfg.Ts), substeps, num(cfg.duration), num(cfg.gains.lambda1), num(cfg.gains.lambda2), num(cfg.gains.kD),
      num(cfg.gains.k_hat), num(cfg.plane.k), num(cfg.plane.x0.x()), num(cfg.plane.x0.y()), num(cfg.plane.x0.z()));
  for (int i = 0; i < cfg.gamma_diagonal.size(); ++i) j += (i ? ", " : "") + num(cfg.gamma_diagonal(i));
  j += "],\n";
  if (cfg.task == control::TaskKind::PositionOrientation) j += fmt::format("    \"kD_orientation\": {},\n", num(cfg.gains.kD_orientation));
  j += fmt::format("    \"slide_lapse_from\": \"{}\"\n  }}\n}}\n",
                   cfg.trajectory.lapse_from == control::SegmentStart::AfterPrevious ? "approach_end" : "force_switch");
  return j;
}

std::string summary_table(const std::vector<CaseResult>& results) {
  struct Row {
    const char* name;
    double Summary::*field;
    const char* fmt;
  };
  static const Row rows[] = {
      {"contact_time_s", &Summary::contact_time_s, "{:>14.6g}"},
      {"force_desired_N", &Summary::force_desired_N, "{:>14.6g}"},
      {"force_peak_N", &Summary::force_peak_N, "{:>14.6g}"},
      {"force_final_N", &Summary::force_final_N, "{:>14.6g}"},
      {"force_rms_error_sliding_N", &Summary::force_rms_error_sliding_N, "{:>14.6g}"},
      {"force_estimate_error_rms_N", &Summary::force_estimate_error_rms_N, "{:>14.6g}"},
      {"z_error_max_sliding_m", &Summary::z_error_max_sliding_m, "{:>14.4e}"},
      {"z_error_final_m", &Summary::z_error_final_m, "{:>14.4e}"},
      {"orientation_error_max_sliding_rad", &Summary::orientation_error_max_sliding_rad, "{:>14.4e}"},
      {"param_error_norm_initial", &Summary::param_error_norm_initial, "{:>14.6g}"},
      {"param_error_norm_max", &Summary::param_error_norm_max, "{:>14.6g}"},
      {"param_error_norm_final", &Summary::param_error_norm_final, "{:>14.6g}"},
      {"wall_time_s", &Summary::wall_time_s, "{:>14.6g}"},
  };
  const bool oriented = !results.empty() && results.front().task == control::TaskKind::PositionOrientation;
  std::string t = fmt::format("{:<34}", "metric");
  for (const auto& r : results) t += fmt::format("{:>14}", fmt::format("case ({})", r.id));
  t += "\n" + std::string(34 + 14 * results.size(), '-') + "\n";
  for (const auto& row : rows) {
    if (!oriented && row.field == &Summary::orientation_error_max_sliding_rad) continue;
    t += fmt::format("{:<34}", row.name);
    for (const auto& r : results) t += fmt::format(fmt::runtime(row.fmt), r.summary.*row.field);
    t += "\n";
  }
  t += fmt::format("{:<34}", "status");
  for (const auto& r : results) t += fmt::format("{:>14}", control::to_string(r.run.status));
  return t + "\n";
}

std::string gnuplot_script(const std::vector<CaseResult>& results, const std::string& dir) {
  // Column numbers in the CSV (1-based), from its layout.
  const int n = results.empty() || results.front().run.samples.empty() ? 3 : int(results.front().run.samples.front().step.q.size());
  const int p = results.empty() || results.front().run.samples.empty() ? 16 : int(results.front().run.samples.front().step.pi_hat.size());
  const std::string robot = results.empty() ? std::string() : " (" + results.front().robot + ")";
  const bool oriented = !results.empty() && results.front().task == control::TaskKind::PositionOrientation;
  const int c_x = 2 + 2 * n, c_z = c_x + 2, c_xd = c_x + 3, c_zd = c_x + 5;
  const int c_err = c_x + 12 + n + p;
  const int c_fx = c_err + 2 + (oriented ? 4 : 0);  // f_true_x: the plane's force, also in case (e)
  const char* colors[5] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  // Case (d) is drawn in Figs 3 and 4 (z error, parameter error) next to (b) and (c); Figs 1 and
  // 2 are the paper's (a)-(c), unless (d) is all there is.
  const bool only_d = std::all_of(results.begin(), results.end(), [](const CaseResult& r) { return r.id == 'd'; });
  std::ostringstream s;
  s << "# Figures 1-4 of the case study (dynreg-casestudy). Run: gnuplot figures.gp\n"
    << "set datafile separator ','\nset grid\nset key top right\n";
  auto file = [&](char id) { return gp_quote((fs::path(dir) / csv_name(id)).string()); };
  struct Fig {
    const char* name;
    const char* title;
    const char* xlabel;
    const char* ylabel;
  };
  const Fig figs[4] = {{kFigures[0], "Fig. 1  Contact force", "time [s]", "force f_x [N]"},
                       {kFigures[1], "Fig. 2  Desired (dashed) and actual paths in the xz plane", "x [m]", "z [m]"},
                       {kFigures[2], "Fig. 3  z component of the position error", "time [s]", "z - z_d [m]"},
                       {kFigures[3], "Fig. 4  Norm of the parameter error", "time [s]", "parameter error norm"}};
  for (int f = 0; f < 4; ++f) {
    std::ostringstream plot;
    plot << "plot ";
    bool first = true;
    for (size_t i = 0; i < results.size(); ++i) {
      const char id = results[i].id;
      if (id == 'd' && f < 2 && !only_d) continue;
      const char* col = colors[(id - 'a') % 5];
      const char* dash = id == 'd' ? " dt 2" : "";  // (d) lies close to (c): dashed over it
      if (!first) plot << ", \\\n     ";
      first = false;
      switch (f) {
        case 0: plot << file(id) << fmt::format(" skip 1 using 1:{} with lines lw 2{} lc rgb '{}' title 'case ({})'", c_fx, dash, col, id); break;
        case 1: plot << file(id) << fmt::format(" skip 1 using {}:{} with lines lw 2{} lc rgb '{}' title 'case ({})'", c_x, c_z, dash, col, id); break;
        case 2: plot << file(id) << fmt::format(" skip 1 using 1:(${}-${}) with lines lw 2{} lc rgb '{}' title 'case ({})'", c_z, c_zd, dash, col, id); break;
        case 3: plot << file(id) << fmt::format(" skip 1 using 1:{} with lines lw 2{} lc rgb '{}' title 'case ({})'", c_err, dash, col, id); break;
      }
    }
    if (f == 1 && !results.empty()) {
      plot << ", \\\n     " << file(results.front().id)
           << fmt::format(" skip 1 using {}:{} with lines dt 2 lw 2 lc rgb 'black' title 'desired'", c_xd, c_zd);
    }
    for (const char* term : {"pngcairo size 900,600 font 'sans,11'", "svg size 900,600 dynamic font 'sans,11'"}) {
      const bool png = std::string(term).rfind("png", 0) == 0;
      s << "\nset terminal " << term << "\nset output "
        << gp_quote((fs::path(dir) / (std::string(figs[f].name) + (png ? ".png" : ".svg"))).string()) << "\n"
        << "set title " << gp_quote(figs[f].title + robot) << "\nset xlabel " << gp_quote(figs[f].xlabel)
        << "\nset ylabel " << gp_quote(figs[f].ylabel) << "\n"
        << plot.str() << "\nunset output\n";
    }
  }
  return s.str();
}

std::vector<std::string> output_files(const std::vector<CaseResult>& results) {
  std::vector<std::string> files;
  for (const auto& r : results) files.push_back(csv_name(r.id));
  for (const char* f : kFigures) {
    files.push_back(std::string(f) + ".png");
    files.push_back(std::string(f) + ".svg");
  }
  files.push_back("figures.gp");
  files.push_back("summary.json");
  return files;
}

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream os(path, std::ios::binary);
  os << text;
  os.close();
  if (!os) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

void run_gnuplot(const std::string& gnuplot, const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  std::string a0 = gnuplot, a1 = script.string();
  char* argv[] = {a0.data(), a1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, gnuplot.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot run '{}' to draw the figures (is gnuplot installed?)", gnuplot));
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream is(log);
    std::stringstream ss;
    ss << is.rdbuf();
    throw std::runtime_error(fmt::format("gnuplot failed drawing the figures:\n{}", ss.str()));
  }
}

}  // namespace

void write_outputs(const std::string& out_dir, const std::vector<CaseResult>& results, const CaseStudyConfig& cfg,
                   const std::string& gnuplot) {
  std::error_code ec;
  const fs::path out(out_dir);
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw std::runtime_error(fmt::format("cannot create output directory '{}': {}", out_dir, ec ? ec.message() : "not a directory"));
  }
  std::string tmpl = (out / ".dynreg-casestudy-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    throw std::runtime_error(fmt::format("cannot write into output directory '{}': {}", out_dir, std::strerror(errno)));
  }
  const fs::path staging(tmpl);
  try {
    for (const auto& r : results) {
      std::ofstream os(staging / csv_name(r.id), std::ios::binary);
      write_csv(os, r);
      os.close();
      if (!os) throw std::runtime_error(fmt::format("cannot write {}", (staging / csv_name(r.id)).string()));
    }
    write_text(staging / "summary.json", summary_json(results, cfg));
    // The script kept in the output refers to the final location of the CSVs; the one run now
    // to the staging directory.
    write_text(staging / "figures.gp", gnuplot_script(results, "."));
    write_text(staging / ".figures-staging.gp", gnuplot_script(results, staging.string()));
    run_gnuplot(gnuplot, staging / ".figures-staging.gp", staging / ".gnuplot.log");
    const auto files = output_files(results);
    for (const auto& f : files) {
      if (!fs::exists(staging / f) || fs::file_size(staging / f) == 0) {
        throw std::runtime_error(fmt::format("output file {} was not produced", f));
      }
    }
    for (const auto& f : files) fs::rename(staging / f, out / f);
  } catch (const std::exception& e) {
    fs::remove_all(staging, ec);
    throw std::runtime_error(fmt::format("no output written to '{}': {}", out_dir, e.what()));
  }
  fs::remove_all(staging, ec);
}

}  // namespace dynreg::casestudy
