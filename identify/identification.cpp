#include "identification.hpp"

#include "butterworth.hpp"
#include "differentiate.hpp"
#include "input_error.hpp"
#include "standard_parameters.hpp"

#include <cmath>

namespace dynreg::ident {

namespace {

Eigen::MatrixXd filtered_or_derived(const Butterworth& bw, const Eigen::MatrixXd& logged, const Eigen::MatrixXd& derived) {
  return logged.size() ? bw.filtfilt_columns(logged) : derived;
}

// "file:line" of the log's last sample, or the log's name for one not read from a file.
std::string end_of(const JointLog& log) {
  return log.last_line > 0 ? log.file + ":" + std::to_string(log.last_line) : log.file;
}

}  // namespace

double filter_edge_seconds(const ProcessingSettings& st) { return st.edge_periods / st.cutoff_hz; }

namespace {

[[noreturn]] void too_few_equations(const std::string& where, Eigen::Index S, size_t rows, int D, int p) {
  throw DataError(where + ": too few samples: " + std::to_string(S) + " samples give " + std::to_string(rows) +
                  " equations after decimation by " + std::to_string(D) + ", the filters' edges and velocity reversals; " +
                  std::to_string(p) + " base parameters need more than " + std::to_string(2 * p) +
                  " (log longer or a higher cut-off)");
}

// Fewer samples than this give no regression (the filters' start-up alone takes more).
constexpr Eigen::Index min_samples = 8;

// D: decimation to 2 fc after the filter, unless the settings fix it.
int decimation_factor(const ProcessingSettings& st, double sample_rate) {
  return st.decimation > 0 ? st.decimation : std::max(1, static_cast<int>(std::floor(sample_rate / (2 * st.cutoff_hz))));
}

// The equations of one regular log, however few.
RegressionData regression_part(const RobotModel& r, const ParameterRoles& roles, const JointLog& log, const ProcessingSettings& st) {
  const int n = r.dof, p = r.num_base;
  // The payload link's ten standard columns ride along after the p base columns.
  const int extra = st.payload_link >= 0 ? theta_layout::per_link : 0, cols = p + extra;
  const Eigen::Index S = log.t.size();
  RegressionData d;
  d.sample_rate = 1 / log.dt();
  if (!(st.cutoff_hz < 0.5 * d.sample_rate))
    throw DataError(log.file + ": the filter cut-off " + number_text(st.cutoff_hz, 6) + " Hz is not below half the sample rate (" +
                    number_text(0.5 * d.sample_rate, 6) + " Hz of a " + number_text(d.sample_rate, 6) +
                    " Hz log): give a lower --cutoff");
  if (S < min_samples) throw DataError(end_of(log) + ": too few samples: " + std::to_string(S));
  const Butterworth bw(st.filter_order, st.cutoff_hz, d.sample_rate);
  const double h = log.dt();
  const Eigen::MatrixXd q = bw.filtfilt_columns(log.q);
  const Eigen::MatrixXd qd = filtered_or_derived(bw, log.qd, first_derivative(q, h));
  const Eigen::MatrixXd qdd = filtered_or_derived(bw, log.qdd, second_derivative(q, h));

  // Regressor time series per joint (S x cols each), then parallel filtering.
  std::vector<Eigen::MatrixXd> Yj(static_cast<size_t>(n), Eigen::MatrixXd(S, cols));
  RowMatrix Y(n, p), Ystd(extra ? n : 0, extra ? r.num_std : 0);
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::VectorXd qs = q.row(s).transpose(), qds = qd.row(s).transpose(), qdds = qdd.row(s).transpose();
    r.regressor_id(qs.data(), qds.data(), qdds.data(), Y.data());
    // The inverse-dynamics form of the standard regressor: sigma = qd, sigmad = qdd.
    if (extra) r.regressor_std(qs.data(), qds.data(), qds.data(), qdds.data(), Ystd.data());
    for (int j = 0; j < n; ++j) {
      Yj[static_cast<size_t>(j)].row(s).head(p) = Y.row(j);
      if (extra) Yj[static_cast<size_t>(j)].row(s).tail(extra) = Ystd.row(j).segment(theta_layout::link_offset(st.payload_link), extra);
    }
  }
  const Eigen::MatrixXd tau_f = bw.filtfilt_columns(log.tau);
  d.decimation = decimation_factor(st, d.sample_rate);
  const int D = d.decimation;
  const Eigen::Index kept = (S + D - 1) / D;
  d.t = decimate_rows(log.t, D);
  d.tau_measured = decimate_rows(log.tau, D);
  d.tau_filtered = decimate_rows(tau_f, D);
  std::vector<Eigen::MatrixXd> Wj(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) Wj[static_cast<size_t>(j)] = decimate_rows(bw.filtfilt_columns(Yj[static_cast<size_t>(j)]), D);
  for (Eigen::Index k = 0; k < kept; ++k) {
    Eigen::MatrixXd Yk(n, p);
    for (int j = 0; j < n; ++j) Yk.row(j) = Yj[static_cast<size_t>(j)].row(k * D).head(p);
    d.Y.push_back(Yk);
  }
  // Joint j's rows whose filter window reaches a time with |qd_j| < reversal_velocity: the
  // parallel filter spreads whatever happens at a reversal over that window.
  const Eigen::Index half = static_cast<Eigen::Index>(std::ceil(st.reversal_window_periods * d.sample_rate / st.cutoff_hz));
  std::vector<std::vector<bool>> slow(static_cast<size_t>(n), std::vector<bool>(static_cast<size_t>(S), false));
  for (int j = 0; j < n; ++j) {
    if (!roles.coulomb_modelled[static_cast<size_t>(j)]) continue;
    for (Eigen::Index s = 0; s < S; ++s)
      if (std::abs(qd(s, j)) < st.reversal_velocity)
        for (Eigen::Index u = std::max<Eigen::Index>(0, s - half); u <= std::min(S - 1, s + half); ++u) slow[static_cast<size_t>(j)][static_cast<size_t>(u)] = true;
  }
  d.rows_dropped.assign(static_cast<size_t>(n), 0);
  // The first and last cut-off period of the log: the filters' start and end transients.
  const Eigen::Index edge = static_cast<Eigen::Index>(std::ceil(st.edge_periods * d.sample_rate / st.cutoff_hz));
  std::vector<std::pair<Eigen::Index, int>> rows;  // (sample, joint)
  for (Eigen::Index k = 0; k < kept; ++k)
    for (int j = 0; j < n; ++j) {
      if (k * D < edge || k * D > S - 1 - edge) continue;
      if (slow[static_cast<size_t>(j)][static_cast<size_t>(k * D)]) {
        ++d.rows_dropped[static_cast<size_t>(j)];
        continue;
      }
      rows.emplace_back(k, j);
    }
  d.W.resize(static_cast<Eigen::Index>(rows.size()), p);
  d.Wp.resize(static_cast<Eigen::Index>(rows.size()), extra);
  d.y.resize(static_cast<Eigen::Index>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto [k, j] = rows[i];
    d.W.row(static_cast<Eigen::Index>(i)) = Wj[static_cast<size_t>(j)].row(k).head(p);
    if (extra) d.Wp.row(static_cast<Eigen::Index>(i)) = Wj[static_cast<size_t>(j)].row(k).tail(extra);
    d.y[static_cast<Eigen::Index>(i)] = d.tau_filtered(k, j);
    d.joint_of_row.push_back(j);
  }
  return d;
}

Eigen::MatrixXd stacked(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return b;
  Eigen::MatrixXd m(a.rows() + b.rows(), a.cols());
  m << a, b;
  return m;
}

}  // namespace

RegressionData build_regression(const RobotModel& r, const ParameterRoles& roles, const JointLog& log, const ProcessingSettings& st) {
  RegressionData d = regression_part(r, roles, log, st);
  if (d.W.rows() <= 2 * r.num_base) too_few_equations(end_of(log), log.t.size(), static_cast<size_t>(d.W.rows()), d.decimation, r.num_base);
  return d;
}

RegressionData build_regression(const RobotModel& r, const ParameterRoles& roles, const PreparedLog& log, const ProcessingSettings& st) {
  RegressionData d;
  d.sample_rate = log.report.rate;
  d.decimation = decimation_factor(st, log.report.rate);
  d.rows_dropped.assign(static_cast<size_t>(r.dof), 0);
  Eigen::Index samples = 0;
  std::string where;
  for (size_t k = 0; k < log.segments.size(); ++k) {
    const JointLog& seg = log.segments[k];
    samples += seg.t.size();
    where = end_of(seg);
    // Too short to give a row: the segment's edges overlap (or fewer samples than the filter needs).
    if (log.report.segments[k].duration <= 2 * filter_edge_seconds(st) || seg.t.size() < min_samples) {
      d.segment_equations.push_back(0);
      continue;
    }
    const RegressionData part = regression_part(r, roles, seg, st);
    d.segment_equations.push_back(static_cast<int>(part.W.rows()));
    d.sample_rate = part.sample_rate, d.decimation = part.decimation;
    d.W = stacked(d.W, part.W);
    if (part.Wp.cols()) d.Wp = stacked(d.Wp, part.Wp);
    d.y = stacked(d.y, part.y);
    d.joint_of_row.insert(d.joint_of_row.end(), part.joint_of_row.begin(), part.joint_of_row.end());
    d.t = stacked(d.t, part.t);
    d.tau_measured = stacked(d.tau_measured, part.tau_measured);
    d.tau_filtered = stacked(d.tau_filtered, part.tau_filtered);
    d.Y.insert(d.Y.end(), part.Y.begin(), part.Y.end());
    for (size_t j = 0; j < d.rows_dropped.size(); ++j) d.rows_dropped[j] += part.rows_dropped[j];
  }
  if (d.W.rows() <= 2 * r.num_base) too_few_equations(where, samples, static_cast<size_t>(d.W.rows()), d.decimation, r.num_base);
  return d;
}

IdentificationResult identify(const RobotModel& r, const ParameterRoles& roles, const std::vector<std::string>& names,
                              const RegressionData& data, const RegressionData* validation, const Eigen::VectorXd& theta_prior,
                              const ProcessingSettings& st, const ConsistencySettings& cs) {
  IdentificationResult res;
  res.ols = ordinary_least_squares(data.W, data.y, data.joint_of_row, r.dof, st.min_excitation);
  res.wls = weighted_least_squares(data.W, data.y, data.joint_of_row, r.dof, st.min_excitation);
  if (!res.wls.badly_excited.empty()) {
    std::string list;
    for (int i : res.wls.badly_excited) list += (list.empty() ? "" : ", ") + names[static_cast<size_t>(i)];
    res.warnings.push_back("warning: the data do not excite " + std::to_string(res.wls.badly_excited.size()) +
                           " base parameter(s) enough to identify them: " + list +
                           " (their regressor columns lie within 1e-3 of the span of the others); their estimates are meaningless");
  }
  res.rms_identification = res.wls.rms_per_joint;
  // Information matrix of the WLS estimate: W^T S^-1 W / s_w^2 = Cov^-1, formed directly so
  // that a badly excited direction gets zero weight instead of an infinite variance.
  Eigen::VectorXd w(data.W.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = 1 / res.wls.joint_sigma[data.joint_of_row[static_cast<size_t>(i)]];
  const Eigen::MatrixXd Ww = w.asDiagonal() * data.W;
  const double s2 = (w.asDiagonal() * (data.y - data.W * res.wls.pi_hat)).squaredNorm() /
                    static_cast<double>(data.W.rows() - data.W.cols());
  const Eigen::MatrixXd information = Ww.transpose() * Ww / s2;
  res.consistent = consistent_estimate(base_map(r), res.wls.pi_hat, information, theta_prior, roles, cs);
  if (validation) {
    const auto rms = [&](const Eigen::VectorXd& pi) { return rms_per_joint(validation->W, validation->y, pi, validation->joint_of_row, r.dof); };
    res.rms_validation = rms(res.wls.pi_hat);
    res.rms_validation_ols = rms(res.ols.pi_hat);
    res.rms_validation_consistent = rms(res.consistent.pi);
    res.validation_torque_rms = rms(Eigen::VectorXd::Zero(r.num_base));
  }
  return res;
}

}  // namespace dynreg::ident
