#include "robot_loader.hpp"

#include "pipeline.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

extern char** environ;

namespace fs = std::filesystem;

namespace dynreg::loader {
namespace {

// A tiny file compiled into every robot.so next to the generated code: it tells a process that
// finds the library in the cache (and so never ran the generator) the robot's name and shapes,
// straight from the macros of the generated header.
std::string shim_source(const std::string& robot) {
  return "// dynreg loader shim: name and shapes of the robot in this library.\n#include \"" + robot +
         ".h\"\nextern \"C\" const char* dynreg_loader_robot_name(void) { return \"" + robot +
         "\"; }\nextern \"C\" void dynreg_loader_shape(int s[3]) { s[0] = " + robot + "_DOF; s[1] = " + robot +
         "_NUM_BASE_PARAMS; s[2] = " + robot + "_NUM_STD_PARAMS; }\n";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A name no other process or thread uses, for the temporary build folder.
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  return std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + std::to_string(rd());
}

// Runs the compiler without a shell (no quoting issues with odd paths); its output goes to `log`.
void compile(const std::string& compiler, const fs::path& src, const fs::path& out, const fs::path& log) {
  const std::string include = "-I" + src.string();
  std::vector<std::string> args = {compiler, "-std=c++17", "-O2", "-shared", "-fPIC", include};
  for (const auto& e : fs::directory_iterator(src))
    if (e.path().extension() == ".cpp") args.push_back(e.path().string());
  args.insert(args.end(), {"-o", out.string()});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, compiler.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw LoadError("cannot run the C++ compiler '" + compiler + "': " + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw LoadError("waiting for the C++ compiler failed: " + std::string(std::strerror(errno)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string msg = read_text(log);
    if (msg.size() > 2000) msg = msg.substr(0, 2000) + "...";
    throw LoadError("the C++ compiler '" + compiler + "' failed on the generated code of " + src.string() + ":\n" + msg);
  }
}

template <class F>
F symbol(void* h, const std::string& name, const std::string& lib) {
  void* s = ::dlsym(h, name.c_str());
  if (!s) throw LoadError(lib + ": symbol '" + name + "' not found");
  return reinterpret_cast<F>(s);
}

}  // namespace

std::string default_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "dynreg").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "dynreg").string();
  throw LoadError("no cache folder: neither XDG_CACHE_HOME nor HOME is set");
}

std::string cache_key(const std::string& bytes, const std::string& base, const std::string& tip) {
  // A file's own key stays what it was; a chain selection is hashed with the bytes (NUL cannot
  // occur in a link name, so no two selections give the same text).
  const std::string chain = base.empty() && tip.empty() ? "" : std::string("\0base=", 6) + base + std::string("\0tip=", 5) + tip;
  return gen::sha256_hex(bytes + chain) + "-" DYNREG_VERSION;
}

// The friend of LoadedRobot fills it (the members are private on purpose: a LoadedRobot is only
// ever a consistent view of one open library).
LoadedRobot load_robot(const std::string& robot_file, const LoadOptions& opt) {
  std::ifstream in(robot_file, std::ios::binary);
  std::string bytes;
  if (in && fs::is_regular_file(robot_file)) {
    std::stringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  } else {
    try {
      gen::parse_robot_file(robot_file, {opt.base, opt.tip});  // throws the generator's own message
    } catch (const gen::InputError& e) {
      throw RobotFileError(e.what());
    }
    throw RobotFileError(robot_file + ": cannot read robot file");
  }
  const fs::path dir = fs::path(opt.cache_dir.empty() ? default_cache_dir() : opt.cache_dir) / cache_key(bytes, opt.base, opt.tip);
  const fs::path lib = dir / "robot.so";

  // dlopens the finished robot.so and fills the function table; LoadError if it is not one.
  auto open = [&](bool compiled_now) {
    LoadedRobot r;
    r.library_path_ = lib.string();
    r.compiled_now_ = compiled_now;
    void* h = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) throw LoadError(std::string("cannot load ") + lib.string() + ": " + ::dlerror());
    r.handle_ = std::shared_ptr<void>(h, [](void* p) { ::dlclose(p); });
    auto name = symbol<const char* (*)()>(h, "dynreg_loader_robot_name", lib.string());
    auto shape = symbol<void (*)(int*)>(h, "dynreg_loader_shape", lib.string());
    r.name_ = name();
    int s[3];
    shape(s);
    RobotModel& m = r.model_;
    const std::string& n = r.name_;
    const std::string& L = r.library_path_;
    m.name = name();  // static storage of the library, which lives as long as any copy of r (handle_)
    m.dof = s[0], m.num_base = s[1], m.num_std = s[2];
    m.regressor = symbol<decltype(m.regressor)>(h, n + "_regressor", L);
    m.regressor_id = symbol<decltype(m.regressor_id)>(h, n + "_regressor_id", L);
    m.regressor_std = symbol<decltype(m.regressor_std)>(h, n + "_regressor_std", L);
    m.base_parameters = symbol<decltype(m.base_parameters)>(h, n + "_base_parameters", L);
    m.mass_matrix = symbol<decltype(m.mass_matrix)>(h, n + "_mass_matrix", L);
    m.coriolis_matrix = symbol<decltype(m.coriolis_matrix)>(h, n + "_coriolis_matrix", L);
    m.gravity = symbol<decltype(m.gravity)>(h, n + "_gravity", L);
    m.position = symbol<decltype(m.position)>(h, n + "_position", L);
    m.jacobian = symbol<decltype(m.jacobian)>(h, n + "_jacobian", L);
    m.jacobian_dot_times = symbol<decltype(m.jacobian_dot_times)>(h, n + "_jacobian_dot_times", L);
    m.geometric_jacobian = symbol<decltype(m.geometric_jacobian)>(h, n + "_geometric_jacobian", L);
    m.nominal_standard_parameters =
        symbol<decltype(m.nominal_standard_parameters)>(h, n + "_nominal_standard_parameters", L);
    m.regressor_times = symbol<decltype(m.regressor_times)>(h, n + "_regressor_times", L);
    m.regressor_transpose_times = symbol<decltype(m.regressor_transpose_times)>(h, n + "_regressor_transpose_times", L);
    m.inverse_dynamics = symbol<decltype(m.inverse_dynamics)>(h, n + "_inverse_dynamics", L);
    // Not every robot has the task-space functions (RobotModel: null then).
    m.task_regressor = reinterpret_cast<decltype(m.task_regressor)>(::dlsym(h, (n + "_task_regressor").c_str()));
    m.task_velocity = reinterpret_cast<decltype(m.task_velocity)>(::dlsym(h, (n + "_task_velocity").c_str()));
    auto base = symbol<const char* const*>(h, n + "_base_parameter_names", L);
    auto std_names = symbol<const char* const*>(h, n + "_standard_parameter_names", L);
    r.base_names_.assign(base, base + m.num_base);
    r.std_names_.assign(std_names, std_names + m.num_std);
    return r;
  };

  if (fs::is_regular_file(lib)) {
    try {
      return open(false);
    } catch (const LoadError&) {
      // A damaged entry (e.g. a disk filled up mid-copy by hand): rebuild it below.
    }
  }

  gen::PipelineResult p;
  try {
    p = gen::run_pipeline(robot_file, gen::ChainSelection{opt.base, opt.tip}, gen::EmitOptions{});
  } catch (const gen::InputError& e) {
    throw RobotFileError(e.what());
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw LoadError("cannot create the cache folder " + dir.string() + ": " + ec.message());
  const fs::path tmp = dir / (".tmp-" + unique_suffix());
  // Whatever happens below, this process's temporary folder goes.
  struct Cleanup {
    fs::path p, entry;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(p, e);
      fs::remove(entry, e);  // only if empty: a failed first build leaves no entry behind
    }
  } cleanup{tmp, dir};
  try {
    gen::write_files((tmp / "src").string(), p.code.files);
    std::ofstream(tmp / "src" / "dynreg_loader_shim.cpp") << shim_source(p.model.name);
  } catch (const std::exception& e) {
    throw LoadError(std::string("cannot write the generated code into the cache: ") + e.what());
  }
  const std::string compiler = opt.compiler.empty() ? std::string(DYNREG_CXX_COMPILER) : opt.compiler;
  compile(compiler, tmp / "src", tmp / "robot.so", tmp / "compile.log");
  fs::rename(tmp / "robot.so", lib, ec);
  if (ec) throw LoadError("cannot move the compiled robot into the cache (" + lib.string() + "): " + ec.message());
  // Keep the generated source beside the library for the curious; a concurrent process may have
  // put its (identical) copy there first, which is fine.
  fs::rename(tmp / "src", dir / "src", ec);
  return open(true);
}

}  // namespace dynreg::loader
