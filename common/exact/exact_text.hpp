#pragma once
// An exact GiNaC value as the generator's rooms print and use it: its text ("1/2*pi", as GiNaC
// prints it) and its double. For the GiNaC side only (generator, cli, Python's info, tests): the
// runtime never includes it.
#include <ginac/ginac.h>

#include <sstream>
#include <string>

namespace dynreg::exact {

inline std::string text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// The value of a constant expression (a number, or pi, sqrt(3) ...) as a double.
inline double to_double(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

}  // namespace dynreg::exact
