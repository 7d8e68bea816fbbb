#pragma once
// Loads any robot file at run time through the generated C ABI, for programs that cannot have the
// robot's generated code linked in (dynreg excite / identify / simulate, the Python bindings):
//
//   robot file --run_pipeline/write_files--> <cache>/<key>/src/<robot>.{h,cpp}
//              --c++ -O2 -shared -fPIC-----> <cache>/<key>/robot.so --dlopen/dlsym--> RobotModel
//
// key = SHA-256 of the robot file's bytes (and of the chain picked out of a URDF, if one is) + "-" +
// the dynreg version, so an edited file, another chain or another generator version never reuses
// a stale library. Safe for concurrent processes: each one builds
// in its own temporary folder and renames the finished library into place (rename is atomic), so
// a reader only ever sees a complete robot.so. This header does not include GiNaC.
#include "robot_model.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dynreg::gen {
struct RobotDescription;
}

namespace dynreg::loader {

struct LoadOptions {
  std::string cache_dir;  // empty: default_cache_dir()
  std::string compiler;   // empty: the C++ compiler CMake found when dynreg was configured
  std::string base, tip;  // URDF: the chain's first and last links (`--base`, `--tip`; empty: default)
};

// The robot file is bad: the message is the generator's "file:line:column: what is wrong".
class RobotFileError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Anything else: no cache folder, compiler missing or failing, dlopen/dlsym failure.
class LoadError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LoadedRobot;
namespace detail {
// Both load_robot: `bytes` is the file's content; `desc` its description, parsed here from the
// bytes on a cache miss when null.
LoadedRobot load(const std::string& robot_file, const std::string& bytes, const gen::RobotDescription* desc, const LoadOptions& opt);
}  // namespace detail

class LoadedRobot {
 public:
  const RobotModel& model() const { return model_; }
  int dof() const { return model_.dof; }
  int num_base() const { return model_.num_base; }
  int num_std() const { return model_.num_std; }
  const std::vector<std::string>& base_parameter_names() const { return base_names_; }
  const std::vector<std::string>& standard_parameter_names() const { return std_names_; }
  const std::string& library_path() const { return library_path_; }
  bool compiled_now() const { return compiled_now_; }  // false: taken from the cache

 private:
  friend LoadedRobot detail::load(const std::string&, const std::string&, const gen::RobotDescription*, const LoadOptions&);
  std::shared_ptr<void> handle_;  // dlclose when the last copy goes
  RobotModel model_{};
  std::vector<std::string> base_names_, std_names_;
  std::string library_path_;
  bool compiled_now_ = false;
};

// $XDG_CACHE_HOME/dynreg, else $HOME/.cache/dynreg; LoadError if neither is set.
std::string default_cache_dir();
// The cache entry's name for a robot file's bytes (and the chain picked out of it: base, tip).
std::string cache_key(const std::string& robot_file_bytes, const std::string& base = "", const std::string& tip = "");
LoadedRobot load_robot(const std::string& robot_file, const LoadOptions& options = {});
// The same for a robot file the caller has read (`bytes`, the cache key) and parsed (`desc`,
// generated on a cache miss): the file is not read again.
LoadedRobot load_robot(const std::string& robot_file, const std::string& bytes, const gen::RobotDescription& desc,
                       const LoadOptions& options = {});

}  // namespace dynreg::loader
