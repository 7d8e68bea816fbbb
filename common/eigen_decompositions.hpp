#pragma once
// The dense decompositions of dynamic size that dynreg uses, instantiated once, in
// eigen_decompositions.cpp (library dynreg_eigen_decompositions), instead of in every translation
// unit that uses them. Each is expensive to compile: measured with GCC 12 at -O3, a file that
// only constructs one costs, over the 3.5 s of including <Eigen/Dense>, BDCSVD 62 s (it holds a
// JacobiSVD), JacobiSVD 19 s, CompleteOrthogonalDecomposition 19 s, SelfAdjointEigenSolver 15 s;
// with this header the BDCSVD file took 3.4 s. Include it (instead of <Eigen/Dense>) wherever one
// of them is used, and link dynreg_eigen_decompositions. Fixed-size ones are not listed: each size
// is its own instantiation, and they are cheap.
#include <Eigen/Dense>

extern template class Eigen::BDCSVD<Eigen::MatrixXd>;
extern template class Eigen::JacobiSVD<Eigen::MatrixXd>;
extern template class Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>;
extern template class Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>;
