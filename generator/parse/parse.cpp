// Stage 1: parse. A robot file by its format (YAML robot file or URDF), read with the limits
// every reader shares, and the SHA-256 that names the input in generated headers.
#include "parse.hpp"

#include <nettle/sha2.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace dynreg::gen {

namespace {
constexpr size_t max_file_bytes = 16u << 20;
}  // namespace

// SHA-256 (Nettle), so generated headers name their input by a hash users can check with
// sha256sum.
std::string sha256_hex(const std::string& bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
  uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (uint8_t b : digest) out += hex[b >> 4], out += hex[b & 0xf];
  return out;
}

bool is_urdf_file(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
}

RobotDescription parse_robot_file(const std::string& path, const ChainSelection& chain) {
  return parse_robot_source(read_robot_file_text(path), path, chain);
}

RobotDescription parse_robot_source(const std::string& text, const std::string& path, const ChainSelection& chain) {
  if (is_urdf_file(path)) return parse_urdf_text(text, path, chain);
  if (!chain.base.empty() || !chain.tip.empty())
    throw InputError({path, 0, 0}, "--base and --tip pick a chain out of a URDF tree; a robot file is one chain already");
  return parse_robot_text(text, path);
}

std::string read_robot_file_text(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError({path, 0, 0}, std::string("cannot open robot file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError({path, 0, 0}, "is a directory, not a robot file");
  if (!S_ISREG(st.st_mode)) throw InputError({path, 0, 0}, "not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_file_bytes)
    throw InputError({path, 0, 0}, "robot file too large (" + std::to_string(st.st_size) + " bytes; at most 16 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open robot file: ") + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read robot file");
  return ss.str();
}

}  // namespace dynreg::gen
