// Stage 7: write. The generated files go into their directory as one transaction.
#include "write.hpp"

#include "made_directories.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace dynreg::gen {

// One transaction: every file is first written to a temporary in dir; then each existing target
// is backed up (hard link, or a copy where links are not supported) and the temporaries are
// renamed over the targets. If any step fails, the targets already replaced are restored from
// their backups (or removed if they did not exist before), temporaries and backups are deleted and
// a directory created for the run is removed again, so the directory is exactly as before. Only
// a crash inside the rename loop can leave a mix; the old files are then in .<name>.bak<pid>.
void write_files(const std::string& dir_as_given, const std::vector<GeneratedFile>& files) {
  MadeDirectories made(dir_as_given);  // removed again unless every file is in place
  const std::string& dir = made.dir();
  struct Entry {
    std::string dst, tmp, bak;
    bool tmp_live = false, bak_live = false, replaced = false;
  };
  const std::string tag = std::to_string(getpid());
  std::vector<Entry> es;
  for (const auto& f : files) es.push_back({dir + "/" + f.name, dir + "/." + f.name + ".tmp" + tag, dir + "/." + f.name + ".bak" + tag});
  // Undoes everything; returns what could not be undone ("" if nothing).
  auto rollback = [&]() -> std::string {
    std::string left;
    for (auto it = es.rbegin(); it != es.rend(); ++it) {
      Entry& e = *it;
      if (e.replaced) {
        if (e.bak_live) {
          if (std::rename(e.bak.c_str(), e.dst.c_str()) == 0) e.bak_live = false;
          else left += " " + e.bak;
        } else {
          std::remove(e.dst.c_str());
        }
      }
      if (e.tmp_live) std::remove(e.tmp.c_str());
      if (e.bak_live && !e.replaced) std::remove(e.bak.c_str());
    }
    return left;  // (the directories made for the run go with `made`)
  };
  auto fail = [&](const std::string& what) {
    std::string msg = what + (errno ? std::string(": ") + std::strerror(errno) : std::string());
    std::string left = rollback();
    throw std::runtime_error(msg + (left.empty() ? " (output directory left unchanged)"
                                                 : "; could not restore the previous files, they are kept as" + left));
  };
  // 1. Temporaries.
  for (size_t i = 0; i < files.size(); ++i) {
    errno = 0;
    std::ofstream out(es[i].tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(dir + ": cannot write into output directory");
    es[i].tmp_live = true;
    out << files[i].content;
    out.close();
    if (!out) fail(es[i].tmp + ": write failed");
  }
  // 2. Backups of the files about to be replaced (a directory in the way cannot be backed up:
  // the rename below fails on it and everything is undone).
  for (auto& e : es) {
    struct stat ds {};
    if (lstat(e.dst.c_str(), &ds) != 0 || S_ISDIR(ds.st_mode)) continue;
    std::remove(e.bak.c_str());
    if (link(e.dst.c_str(), e.bak.c_str()) != 0) {
      errno = 0;
      std::ifstream in(e.dst, std::ios::binary);
      std::ofstream out(e.bak, std::ios::binary | std::ios::trunc);
      if (!in || !out) fail(e.dst + ": cannot back up the previous file");
      e.bak_live = true;
      out << in.rdbuf();
      out.close();
      if (!out) fail(e.dst + ": cannot back up the previous file");
    }
    e.bak_live = true;
  }
  // 3. Into place.
  for (auto& e : es) {
    errno = 0;
    if (std::rename(e.tmp.c_str(), e.dst.c_str()) != 0) fail(e.dst + ": cannot rename into place");
    e.tmp_live = false;
    e.replaced = true;
  }
  for (auto& e : es)
    if (e.bak_live) std::remove(e.bak.c_str());
  made.keep();
}

}  // namespace dynreg::gen
