#include "made_directories.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace dynreg {

namespace {
// "out/", "a//b/" -> "out", "a//b": the same directory, named once (mkdir of "out/" after "out"
// would fail with EEXIST). "/" stays "/".
std::string without_trailing_slashes(std::string d) {
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d;
}
}  // namespace

MadeDirectories::MadeDirectories(const std::string& dir) : dir_(without_trailing_slashes(dir)) {
  struct stat st {};
  if (stat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw std::runtime_error(dir_ + ": output path exists and is not a directory");
    return;
  }
  std::vector<std::string> missing;  // innermost first
  for (std::string d = dir_; !d.empty() && d != "/" && d != "." && stat(d.c_str(), &st) != 0 && errno == ENOENT;) {
    missing.push_back(d);
    const size_t slash = d.find_last_of('/');
    d = slash == std::string::npos ? "" : without_trailing_slashes(d.substr(0, slash + 1));
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (mkdir(it->c_str(), 0777) != 0) {
      const int err = errno;
      remove_made();
      throw std::runtime_error(dir_ + ": cannot create output directory: " + std::strerror(err));
    }
    made_.push_back(*it);
  }
  if (stat(dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    const int err = errno;
    remove_made();
    throw std::runtime_error(dir_ + ": cannot create output directory: " + std::strerror(err));
  }
}

void MadeDirectories::remove_made() {
  for (auto m = made_.rbegin(); m != made_.rend(); ++m) rmdir(m->c_str());
  made_.clear();
}

MadeDirectories::~MadeDirectories() {
  if (!kept_) remove_made();
}

std::string directory_of(const std::string& file) {
  const size_t slash = file.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : file.substr(0, slash);
}

OutputFolders::OutputFolders(const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    try {
      made_.push_back(std::make_unique<MadeDirectories>(directory_of(f)));
    } catch (const std::runtime_error& e) {
      remove_unkept();  // what the earlier files made goes again
      throw std::runtime_error("cannot write " + f + ": " + e.what());
    }
  }
}

void OutputFolders::remove_unkept() {
  while (!made_.empty()) made_.pop_back();
}

OutputFolders::~OutputFolders() { remove_unkept(); }

void OutputFolders::keep() {
  for (auto& m : made_) m->keep();
}

}  // namespace dynreg
