#pragma once
// Stage 1 of the generator pipeline: parse.
// Reads a robot file (YAML robot file, or URDF by its .urdf extension) into a RobotDescription.
// Every number is kept exact: decimals become GiNaC rationals, `pi/2` is pi/2. Every error names
// file:line:column and the field.
#include "expression.hpp"
#include "robot_description.hpp"

namespace dynreg::gen {

// Which serial chain of a URDF tree is the robot: from link `base` (default: the root link) to
// link `tip` (default: the child of the last movable joint, when that is unique).
struct ChainSelection {
  std::string base, tip;
};

// A YAML robot file, or a URDF when the name ends in .urdf.
RobotDescription parse_robot_file(const std::string& path, const ChainSelection& chain = {});
// The same from the file's bytes already read (read_robot_file_text), `path` naming it.
RobotDescription parse_robot_source(const std::string& text, const std::string& path, const ChainSelection& chain = {});
bool is_urdf_file(const std::string& path);
// The YAML robot file format (parse.cpp) and URDF (parse_urdf.cpp), from the file's text.
RobotDescription parse_robot_text(const std::string& text, const std::string& file_label);
RobotDescription parse_urdf_text(const std::string& text, const std::string& file_label, const ChainSelection& chain = {});
// The bytes of a robot file (regular, at most 16 MiB), or an InputError naming it.
std::string read_robot_file_text(const std::string& path);

std::string sha256_hex(const std::string& bytes);


}  // namespace dynreg::gen
