// Base parameters, numerically: the stacked regressor has full column rank p (so no base
// parameter is redundant) while Y_std = Y P at random points (so none is missing), with P read
// off the generated base_parameters function column by column.
#include <catch2/catch.hpp>

#include "puma560/puma560.h"
#include "robot_model.hpp"
#include "smart3/smart3.h"

#include "eigen_decompositions.hpp"  // <Eigen/Dense>, the decompositions compiled once

#include <random>

TEST_CASE("base regressor: full column rank, and Y_std = Y P", "[generator][base]") {
  for (const dynreg::RobotModel& M : {DYNREG_ROBOT_MODEL(smart3), DYNREG_ROBOT_MODEL(puma560)}) {
    const int n = M.dof, p = M.num_base, N = M.num_std;
    Eigen::MatrixXd P(p, N);
    for (int j = 0; j < N; ++j) {
      std::vector<double> e(N, 0.0), col(p);
      e[j] = 1;
      M.base_parameters(e.data(), col.data());
      for (int k = 0; k < p; ++k) P(k, j) = col[k];
    }
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-2, 2);
    const int states = 6 * p;
    Eigen::MatrixXd stacked(n * states, p), stacked_std(n * states, N);
    double worst = 0;
    for (int s = 0; s < states; ++s) {
      std::vector<double> q(n), qd(n), sg(n), sgd(n), Y(n * p), Ys(n * N);
      for (int i = 0; i < n; ++i) q[i] = 1.6 * U(rng), qd[i] = U(rng), sg[i] = U(rng), sgd[i] = U(rng);
      M.regressor(q.data(), qd.data(), sg.data(), sgd.data(), Y.data());
      M.regressor_std(q.data(), qd.data(), sg.data(), sgd.data(), Ys.data());
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Ym(Y.data(), n, p), Ysm(Ys.data(), n, N);
      stacked.block(n * s, 0, n, p) = Ym;
      stacked_std.block(n * s, 0, n, N) = Ysm;
      worst = std::max(worst, (Ysm - Ym * P).cwiseAbs().maxCoeff() / std::max(1.0, Ysm.cwiseAbs().maxCoeff()));
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked), svd_std(stacked_std);
    auto rank = [](const Eigen::VectorXd& s) {
      int r = 0;
      for (int i = 0; i < s.size(); ++i) r += s(i) > 1e-9 * s(0);
      return r;
    };
    INFO(M.name << ": sigma_min/sigma_max of the stacked base regressor "
                << svd.singularValues()(p - 1) / svd.singularValues()(0) << ", |Y_std - Y P| " << worst);
    CHECK(rank(svd.singularValues()) == p);
    CHECK(rank(svd_std.singularValues()) == p);  // the standard regressor spans no more than the base one
    CHECK(worst <= 1e-12);
  }
}
