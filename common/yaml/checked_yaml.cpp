// The checked-YAML core (checked_yaml.hpp).
#include "checked_yaml.hpp"

#include <algorithm>
#include <set>

namespace dynreg::yaml {

SourcePos Source::at(const YAML::Node& n) const {
  if (!n.IsDefined()) return {file_, 0, 0};
  if (n.IsNull())
    for (const auto& [v, k] : null_values_)
      if (v.is(n)) return at(k);
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void Source::note_null_values(const YAML::Node& map) {
  if (!map.IsMap()) return;
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->second.IsNull() && !it->first.IsNull()) null_values_.emplace_back(it->second, it->first);
}

std::string Source::kind(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (n.IsNull()) return "empty";
  return "a scalar";
}

Source::KeyProblem Source::key_problem(const YAML::Node& map, const std::vector<std::string>& required,
                                       const std::vector<std::string>& optional) const {
  std::vector<std::string> all = required;
  all.insert(all.end(), optional.begin(), optional.end());
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) return {KeyProblem::not_a_name, it->first.IsNull() ? map : it->first, "", ""};
    const std::string key = it->first.Scalar();
    if (std::find(all.begin(), all.end(), key) == all.end()) return {KeyProblem::unknown, it->first, key, closest_name(key, all)};
    if (!seen.insert(key).second) return {KeyProblem::duplicate, it->first, key, ""};
  }
  for (const std::string& r : required)
    if (!seen.count(r)) return {KeyProblem::missing, map, r, ""};
  return {};
}

}  // namespace dynreg::yaml
