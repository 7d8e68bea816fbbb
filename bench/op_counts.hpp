#pragma once
// Reads the operation counts that the generator writes into every generated header:
//   // ops <robot>_<function>  before mul=.. add=.. calls=..  after mul=.. add=.. calls=..
// The bench reports what the checked-in files say, never numbers of its own.
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace dynreg::bench {

struct OpLine {
  std::string function;  // e.g. puma560_regressor_id
  long before_mul = 0, before_add = 0, before_calls = 0;
  long after_mul = 0, after_add = 0, after_calls = 0;
};

inline std::vector<OpLine> read_op_counts(const std::string& header_path) {
  std::ifstream in(header_path);
  std::vector<OpLine> out;
  static const std::regex re(
      R"(^//\s*ops\s+(\S+)\s+before\s+mul=(\d+)\s+add=(\d+)\s+calls=(\d+)\s+after\s+mul=(\d+)\s+add=(\d+)\s+calls=(\d+))");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, re)) continue;
    OpLine o;
    o.function = m[1];
    o.before_mul = std::stol(m[2]);
    o.before_add = std::stol(m[3]);
    o.before_calls = std::stol(m[4]);
    o.after_mul = std::stol(m[5]);
    o.after_add = std::stol(m[6]);
    o.after_calls = std::stol(m[7]);
    out.push_back(o);
  }
  return out;
}

}  // namespace dynreg::bench
