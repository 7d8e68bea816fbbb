#pragma once
// From a log as a controller writes it to the regular segments identification filters
// (identification.hpp):
//
//   1. trim: the rest at both ends goes (a joint log begins and ends with the arm at rest, which
//      carries no dynamics but the filters' edge transients). The motion begins at the first
//      sample where some joint is more than rest_displacement from its first position and ends at
//      the last one more than that from its last position; trim_margin seconds of rest are kept
//      on both sides (the caller gives the filters' edge, which identification drops anyway);
//   2. gaps: a step longer than gap_steps median steps splits the log into segments, each
//      filtered on its own (a filter run across a gap would smear one segment into the other);
//   3. jitter: a segment whose steps differ from the median by more than 1 % (or any segment when
//      a rate is asked for) is resampled onto a uniform grid of step 1/rate (rate default: 1/the
//      median step of the whole log) by cubic Lagrange interpolation through the four nearest
//      samples (non-uniform nodes). Why cubic: on a sinusoid of frequency f sampled every h the
//      interpolation error is at most (2 pi f h)^4 (9/16) / 24 of its amplitude against
//      (2 pi f h)^2 / 8 for linear interpolation; at identification's default cut-off (5 Hz) and
//      a real controller's 10.6 ms that is 3e-4 against 1.4 %: linear interpolation would bend the
//      passband more than the time stamps' own 1 ms rounding does, cubic does not.
// Time going backwards is refused by the reader (csv_log.hpp) before any of this.
#include "csv_log.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dynreg::ident {

struct PreparationSettings {
  double rate_hz = 0;               // resampling rate; 0: 1 / the median step, and only irregular segments
  double gap_steps = 3;             // a step over this many median steps splits the log
  bool trim = true;                 // drop the rest at both ends (`--no-trim`: keep it)
  double rest_displacement = 1e-3;  // rad or m: farther than this from its rest position, a joint moves
  double trim_margin = 0;           // seconds of rest kept before the motion and after it
  double regular_tolerance = 0.01;  // steps within this fraction of the median are regular
};

// The file's line range [first, last] of a part of the log (0, 0 for a log not read from a file).
struct LineSpan {
  int first = 0, last = 0;
};

// What preparation did, for stdout and result.json.
struct PreparationReport {
  std::string file;
  Eigen::Index samples_read = 0;
  double mean_step = 0, max_step = 0, median_step = 0;  // of the log as read (after trimming)
  bool resampled = false;
  double rate = 0;                               // Hz of the segments (resampled or as logged)
  std::optional<LineSpan> trimmed_begin, trimmed_end;
  std::vector<std::pair<int, double>> gaps;      // (line after the gap, step in s)
  struct Segment {
    LineSpan lines;
    double duration;
    Eigen::Index samples;  // after resampling
  };
  std::vector<Segment> segments;
  std::vector<SkippedRow> skipped;               // the reader's corrupted rows left out
  bool velocities_logged = false;
  std::string method() const;                    // "cubic Lagrange (4 nearest samples)" or "none"
};

struct PreparedLog {
  std::vector<JointLog> segments;  // regular: constant step; lines and durations in report.segments
  PreparationReport report;
};

// DataError (naming the file) if a setting cannot apply, e.g. a rate the log cannot carry.
PreparedLog prepare_log(const JointLog& raw, const PreparationSettings& settings);

// The report as lines for stdout, each beginning with the file's name.
std::vector<std::string> describe(const PreparationReport& report);

// Interpolation at times `at` (increasing, within [t.front(), t.back()]) of the columns of x
// sampled at increasing times t: cubic Lagrange through the four nearest samples.
Eigen::MatrixXd resample_cubic(const Eigen::VectorXd& t, const Eigen::MatrixXd& x, const Eigen::VectorXd& at);

}  // namespace dynreg::ident
