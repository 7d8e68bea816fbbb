#pragma once
// A NumericRobot as a small text file, so that the callgrind drivers (bench/callgrind.sh), which
// are built without GiNaC, get the robot's numbers from the robot file through dynreg_bench
// (`dynreg_bench --dump-geometry ROBOT.yaml`) instead of a second hand-typed copy.
//
// Format (whitespace separated):
//   n previous_frame gx gy gz
//   then per joint: prismatic a alpha d theta rotor gear_ratio
#include <cstdio>
#include <stdexcept>
#include <string>

#include "numeric_rnea.hpp"

namespace dynreg::bench {

inline void write_geometry(std::FILE* f, const NumericRobot& r) {
  std::fprintf(f, "%d %d %.17g %.17g %.17g\n", r.n, r.previous_frame ? 1 : 0, r.gravity[0], r.gravity[1],
               r.gravity[2]);
  for (int i = 0; i < r.n; ++i) {
    const NumericJoint& j = r.joints[i];
    std::fprintf(f, "%d %.17g %.17g %.17g %.17g %d %.17g\n", j.prismatic ? 1 : 0, j.a, j.alpha, j.d, j.theta,
                 j.rotor ? 1 : 0, j.gear_ratio);
  }
}

inline NumericRobot read_geometry(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) throw std::runtime_error("cannot open geometry file " + path);
  NumericRobot r;
  int pf = 0;
  bool ok = std::fscanf(f, "%d %d %lf %lf %lf", &r.n, &pf, &r.gravity[0], &r.gravity[1], &r.gravity[2]) == 5 &&
            r.n > 0 && r.n <= kMaxDof;
  r.previous_frame = pf != 0;
  for (int i = 0; ok && i < r.n; ++i) {
    NumericJoint& j = r.joints[i];
    int pr = 0, ro = 0;
    ok = std::fscanf(f, "%d %lf %lf %lf %lf %d %lf", &pr, &j.a, &j.alpha, &j.d, &j.theta, &ro, &j.gear_ratio) == 7;
    j.prismatic = pr != 0;
    j.rotor = ro != 0;
  }
  std::fclose(f);
  if (!ok) throw std::runtime_error("malformed geometry file " + path);
  r.prepare();
  return r;
}

}  // namespace dynreg::bench
