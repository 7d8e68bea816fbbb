#pragma once
// Running another program (the C++ compiler of the loader, gnuplot of `dynreg identify --plot`):
// without a shell, so that odd paths need no quoting, with its stdout and stderr in one log file.
#include <string>
#include <vector>

namespace dynreg::process {

struct Outcome {
  int start_error = 0;     // errno of a failed start (not found, not executable), else 0
  bool succeeded = false;  // started, exited, and with status 0
  std::string output;      // what it printed (stdout and stderr), read back from the log
};

// Runs argv[0] (looked up on PATH) with argv and waits for it; its output goes to `log`, which is
// left in place (the caller owns it) except after a failed start, when it is removed.
Outcome run(const std::vector<std::string>& argv, const std::string& log);

}  // namespace dynreg::process
