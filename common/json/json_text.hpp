#pragma once
// JSON text of numbers, strings and arrays, for the files dynreg writes (result.json,
// payload.json, residual.json): numbers to 17 significant digits (they read back as the same
// double), null for inf and NaN (JSON has neither), strings escaped.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace dynreg::json {

std::string number(double v);
std::string string(const std::string& s);
std::string array(const Eigen::VectorXd& v);
std::string array(const std::vector<double>& v);
std::string array(const std::vector<std::string>& v);
std::string array(const std::vector<int>& v);

}  // namespace dynreg::json
