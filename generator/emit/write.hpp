#pragma once
// Stage 7 of the generator pipeline: write.
#include <string>
#include <vector>

namespace dynreg::gen {

struct GeneratedFile {
  std::string name;     // e.g. "smart3.h"
  std::string content;
};

// Writes all files into dir (created if missing, like mkdir -p) atomically: each to a temporary
// file first, renamed into place only when every file was written. On failure nothing is changed.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files);

}  // namespace dynreg::gen
