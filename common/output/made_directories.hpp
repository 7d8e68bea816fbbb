#pragma once
// The directories an output needs, made like `mkdir -p` and undone unless the output was written:
// a command that fails leaves no directory it made behind ("nothing is half-written"). Used by
// the generator's writer and by every command that writes files (excite, simulate, identify,
// identify-payload, observe), so that `-o new/dir/file` works alike everywhere.
#include <memory>
#include <string>
#include <vector>

namespace dynreg {

class MadeDirectories {
 public:
  // Makes `dir` and its missing parents ("out/" and "a//b" name "out" and "a/b"). Throws
  // std::runtime_error "<dir>: cannot create output directory: <reason>" (nothing made then), or
  // "<dir>: output path exists and is not a directory".
  explicit MadeDirectories(const std::string& dir);
  MadeDirectories(const MadeDirectories&) = delete;
  MadeDirectories& operator=(const MadeDirectories&) = delete;
  ~MadeDirectories();  // removes the directories it made (innermost first, empty ones only) unless kept

  void keep() { kept_ = true; }
  const std::string& dir() const { return dir_; }  // the name without trailing slashes

 private:
  void remove_made();  // innermost first; rmdir leaves a folder something was written into
  std::string dir_;
  std::vector<std::string> made_;  // outermost first
  bool kept_ = false;
};

// The directory part of a file path ("." for a bare name): where MadeDirectories makes room.
std::string directory_of(const std::string& file);

// The folders of several output files (a command's result, robot file and plot), each made as
// MadeDirectories makes it and, unless kept, removed again in reverse order: a folder made
// inside one made for an earlier file goes first. Throws std::runtime_error "cannot write <file>:
// <MadeDirectories' message>", nothing made then.
class OutputFolders {
 public:
  explicit OutputFolders(const std::vector<std::string>& files);
  ~OutputFolders();
  OutputFolders(const OutputFolders&) = delete;
  OutputFolders& operator=(const OutputFolders&) = delete;
  void keep();

 private:
  void remove_unkept();  // the last made first
  std::vector<std::unique_ptr<MadeDirectories>> made_;
};

}  // namespace dynreg
