#pragma once
// Outputs of dynreg-casestudy: per-case CSV time histories, the paper's Figures 1–4 (gnuplot,
// PNG and SVG), summary.json and a summary table. All files are first written to a staging
// directory inside the output directory and renamed into place only when every one of them
// (figures included) has been written: a failure leaves no partial output.
#include <iosfwd>
#include <string>
#include <vector>

#include "case_study.hpp"

namespace dynreg::casestudy {

// CSV header and rows: t, q, q̇, x, x_d, f, f_d, τ, π̂, ‖π̂ − π‖, V of eq. (31); for the
// 6-dimensional task also e_o (orientation_error.hpp) and its angle.
void write_csv(std::ostream& os, const CaseResult& r);
// {"cases": {"a": {...}, ...}, "settings": {...}}; NaN is written as null.
std::string summary_json(const std::vector<CaseResult>& results, const CaseStudyConfig& cfg);
std::string summary_table(const std::vector<CaseResult>& results);
// The gnuplot script drawing Figures 1–4 from the CSVs in `dir` into `dir`.
std::string gnuplot_script(const std::vector<CaseResult>& results, const std::string& dir);

// Names of the files write_outputs produces for these results.
std::vector<std::string> output_files(const std::vector<CaseResult>& results);

// Writes everything into out_dir (created if needed). Throws std::runtime_error with a clear
// message if anything cannot be written or gnuplot fails; out_dir then holds nothing new.
void write_outputs(const std::string& out_dir, const std::vector<CaseResult>& results, const CaseStudyConfig& cfg,
                   const std::string& gnuplot = "gnuplot");

}  // namespace dynreg::casestudy
