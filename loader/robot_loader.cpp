#include "robot_loader.hpp"

#include "pipeline.hpp"
#include "process.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace dynreg::loader {
namespace {

// A tiny file compiled into every robot.so next to the generated code: one symbol of a fixed name,
// so that a process that finds the library in the cache (and so never ran the generator, and
// does not know the robot's name) takes the whole function table with one lookup.
std::string shim_source(const std::string& robot) {
  return "// dynreg loader shim: the function table of the robot in this library.\n#include \"" + robot +
         ".h\"\nextern \"C\" const struct dynreg_robot_model* dynreg_loader_robot_model(void) { return " + robot +
         "_robot_model(); }\n";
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
  const process::Outcome r = process::run(args, log.string());
  if (r.start_error != 0) throw LoadError("cannot run the C++ compiler '" + compiler + "': " + std::strerror(r.start_error));
  if (!r.succeeded) {
    std::string msg = r.output;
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
  if (!in || !fs::is_regular_file(robot_file)) {
    try {
      gen::parse_robot_file(robot_file, {opt.base, opt.tip});  // throws the generator's own message
    } catch (const InputError& e) {
      throw RobotFileError(e.what());
    }
    throw RobotFileError(robot_file + ": cannot read robot file");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return detail::load(robot_file, ss.str(), nullptr, opt);
}

LoadedRobot load_robot(const std::string& robot_file, const std::string& bytes, const gen::RobotDescription& desc,
                       const LoadOptions& opt) {
  return detail::load(robot_file, bytes, &desc, opt);
}

LoadedRobot detail::load(const std::string& robot_file, const std::string& bytes, const gen::RobotDescription* desc,
                         const LoadOptions& opt) {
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
    const RobotModel* table = symbol<const RobotModel* (*)()>(h, "dynreg_loader_robot_model", lib.string())();
    // A library of another ABI table (a generator built from other sources, same version) is
    // not read: it is rebuilt like a damaged entry.
    if (!table || !table->abi || std::strcmp(table->abi, DYNREG_ABI_FINGERPRINT) != 0)
      throw LoadError(lib.string() + ": built for another C ABI table than " DYNREG_ABI_FINGERPRINT);
    r.model_ = *table;  // its strings and arrays are the library's, which lives as long as any copy of r
    r.base_names_.assign(table->base_parameter_names, table->base_parameter_names + table->num_base);
    r.std_names_.assign(table->standard_parameter_names, table->standard_parameter_names + table->num_std);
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
    p = desc ? gen::run_pipeline(*desc, gen::EmitOptions{})
             : gen::run_pipeline(gen::parse_robot_source(bytes, robot_file, {opt.base, opt.tip}), gen::EmitOptions{});
  } catch (const InputError& e) {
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
