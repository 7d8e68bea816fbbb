#pragma once
// The identification commands of the `dynreg` CLI: excite, simulate, identify, identify-payload,
// observe (the momentum observer over a log, observe_files.hpp). Each returns the
// exit code (0 success, 1 bad input file, 2 bad usage, 3 cannot write output) and prints errors as
// "file:line:column: message".
#include <string>
#include <vector>

namespace dynreg::cli {

int excite_command(const std::vector<std::string>& args);
int simulate_command(const std::vector<std::string>& args);
int identify_command(const std::vector<std::string>& args);
int identify_payload_command(const std::vector<std::string>& args);
int observe_command(const std::vector<std::string>& args);

}  // namespace dynreg::cli
