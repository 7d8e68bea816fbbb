#include "control/segment_chain.hpp"

#include <stdexcept>

namespace dynreg::control {

int SegmentChain::append(const TrapezoidalSegment& profile, SegmentStart rule, double lapse) {
  if ((profile.start() - end_).norm() > 1e-12) {
    throw std::invalid_argument("segment chain: a segment must start where the chain ends");
  }
  if (!(lapse >= 0.0)) throw std::invalid_argument("segment chain: lapse must be non-negative");
  segments_.push_back({profile, rule, lapse});
  end_ = profile.end();
  return size() - 1;
}

int SegmentChain::append_from_duration(const Eigen::Vector3d& to, double T, double v_max, SegmentStart rule,
                                       double lapse) {
  return append(TrapezoidalSegment::from_duration(end_, to, T, v_max), rule, lapse);
}

std::optional<double> SegmentChain::start_time(int i, std::optional<double> t_switch) const {
  const Entry& e = segments_.at(i);
  if (e.rule == SegmentStart::AfterForceSwitch) {
    if (!t_switch) return std::nullopt;
    return *t_switch + e.lapse;
  }
  if (i == 0) return e.lapse;
  const auto prev_end = end_time(i - 1, t_switch);
  if (!prev_end) return std::nullopt;
  return *prev_end + e.lapse;
}

std::optional<double> SegmentChain::end_time(int i, std::optional<double> t_switch) const {
  const auto t0 = start_time(i, t_switch);
  if (!t0) return std::nullopt;
  return *t0 + segments_.at(i).profile.duration();
}

DesiredMotion SegmentChain::at(double t, std::optional<double> t_switch) const {
  DesiredMotion m;
  m.x = start_;
  for (int i = 0; i < size(); ++i) {
    const auto t0 = start_time(i, t_switch);
    const TrapezoidalSegment& seg = segments_[i].profile;
    if (!t0) continue;  // pending: contributes nothing yet
    const DesiredMotion d = seg.at(t - *t0);
    m.x += d.x - seg.start();
    m.v += d.v;
    m.a += d.a;
  }
  return m;
}

}  // namespace dynreg::control
