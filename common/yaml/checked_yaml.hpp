#pragma once
// A YAML file read with every error at its place: one core for the robot-file reader
// (generator/parse/parse_yaml.cpp) and the case-study configuration (runtime/casestudy/
// case_config.cpp). It says where a node is (file:line:column, an empty value at its key), what
// kind it is, and what is wrong with a mapping's keys (not a name, unknown with the nearest
// allowed one, duplicated, a required one missing); each reader words its own messages.
#include "input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

namespace dynreg::yaml {

class Source {
 public:
  explicit Source(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  // Where `n` is; an empty value's own mark is where the next token starts, so it is placed at
  // its key (once note_null_values saw the mapping). {file, 0, 0} when yaml-cpp has no mark.
  SourcePos at(const YAML::Node& n) const;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const { throw InputError(at(n), what); }
  // Remembers the keys of a mapping's empty values, for at().
  void note_null_values(const YAML::Node& map);

  // "a list", "a mapping", "empty" or "a scalar".
  static std::string kind(const YAML::Node& n);

  // The first thing wrong with the keys of `map` (a mapping): a key that is not a plain name,
  // one that is neither `required` nor `optional` (with the closest of those, in that order,
  // or ""), a duplicate, or a required key that is absent (`node` is then the mapping).
  struct KeyProblem {
    enum Kind { none, not_a_name, unknown, duplicate, missing } kind = none;
    YAML::Node node;
    std::string key, nearest;
  };
  KeyProblem key_problem(const YAML::Node& map, const std::vector<std::string>& required,
                         const std::vector<std::string>& optional) const;

 private:
  std::string file_;
  std::vector<std::pair<YAML::Node, YAML::Node>> null_values_;  // (empty value, its key)
};

}  // namespace dynreg::yaml
