#pragma once
// Desired task-space trajectory x_d(t) made of trapezoidal segments chained as in the paper's
// case study (section 6): each segment starts either a given lapse after the previous segment
// ends, or a given lapse after the force set point switches (the first sensed contact force),
// which is only known at run time. x_d is the start point plus the displacement of every
// segment so far, so it is continuous even if a segment is started before the previous one has
// ended (possible with the "after the force switch" rule).
#include <optional>
#include <vector>

#include "control/trapezoidal_segment.hpp"

namespace dynreg::control {

enum class SegmentStart {
  AfterPrevious,     // lapse after the end of the previous segment (the first: after t = 0)
  AfterForceSwitch,  // lapse after the force set point switched (pending until it has)
};

class SegmentChain {
 public:
  explicit SegmentChain(const Eigen::Vector3d& start) : start_(start), end_(start) {}

  // Appends a segment from the current chain end. Returns its index.
  int append(const TrapezoidalSegment& profile, SegmentStart rule, double lapse);
  // The segment's shape must start where the chain currently ends; this builds it for you.
  int append_from_duration(const Eigen::Vector3d& to, double T, double v_max, SegmentStart rule, double lapse);

  // Start time of segment i given the force-switch time (nullopt: not switched yet); nullopt
  // while the segment is pending.
  std::optional<double> start_time(int i, std::optional<double> force_switch_time) const;
  std::optional<double> end_time(int i, std::optional<double> force_switch_time) const;

  DesiredMotion at(double t, std::optional<double> force_switch_time = std::nullopt) const;

  int size() const { return int(segments_.size()); }
  const TrapezoidalSegment& segment(int i) const { return segments_.at(i).profile; }
  const Eigen::Vector3d& start() const { return start_; }
  const Eigen::Vector3d& end() const { return end_; }

 private:
  struct Entry {
    TrapezoidalSegment profile;
    SegmentStart rule;
    double lapse;
  };
  Eigen::Vector3d start_, end_;
  std::vector<Entry> segments_;
};

}  // namespace dynreg::control
