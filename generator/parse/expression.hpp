#pragma once
// The exact expression language of robot files: numbers (decimals are exact rationals: 5.0e-4 is
// 1/2000), pi, named constants, + - * / ^ (integer powers), parentheses, sqrt, sin, cos. Errors
// point at the offending character.
#include "input_error.hpp"

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>

namespace dynreg::gen {

// Errors point at `pos` advanced to the offending character.
GiNaC::ex parse_expression(const std::string& text, const std::map<std::string, GiNaC::ex>& names,
                           const SourcePos& pos);

// The general form. advance: character offsets in `text` are columns from `pos` (otherwise errors
// point at `pos`). any_name: unknown identifiers become fresh symbols (a syntax check). context:
// the prefix of every message ("'joint 1.a': "). later: constants defined further down, named as
// such when used too early.
GiNaC::ex parse_expression_at(const std::string& text, const std::map<std::string, GiNaC::ex>& names,
                              const SourcePos& pos, bool advance, bool any_name, const std::string& context = "",
                              const std::set<std::string>* later = nullptr);

}  // namespace dynreg::gen
