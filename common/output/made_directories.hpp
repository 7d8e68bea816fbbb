#pragma once
// The directories an output needs, made like `mkdir -p` and undone unless the output was written:
// a command that fails leaves no directory it made behind ("nothing is half-written"). Used by
// the generator's writer and by every command that writes files (excite, simulate, identify,
// identify-payload, observe), so that `-o new/dir/file` works alike everywhere.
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
  const std::vector<std::string>& made() const { return made_; }  // outermost first

 private:
  std::string dir_;
  std::vector<std::string> made_;
  bool kept_ = false;
};

// The directory part of a file path ("." for a bare name): where MadeDirectories makes room.
std::string directory_of(const std::string& file);

}  // namespace dynreg
