// Checks the output of examples/consumer against the textbook dynamics of a 2-link planar arm
// (angles q1 from x0, q2 relative; gravity g along -y0), written here by hand and independently
// of dynreg:
//   M11 = I1 + m1 lc1^2 + I2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
//   M12 = I2 + m2 (lc2^2 + l1 lc2 cos q2),   M22 = I2 + m2 lc2^2
//   h   = m2 l1 lc2 sin q2
//   tau1 = M11 qdd1 + M12 qdd2 - h (2 qd1 qd2 + qd2^2) + (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2)
//   tau2 = M12 qdd1 + M22 qdd2 + h qd1^2 + m2 lc2 g cos(q1 + q2)
// The arm's numbers are those of examples/consumer/planar2.yaml; --m2 X overrides m2 (the test
// edits the robot file and checks that the rebuilt consumer follows).
//
// usage: check_planar2 OUTPUT_FILE [--m2 X]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

static bool read_vector(const std::string& text, const std::string& key, std::vector<double>& v) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + " =", 0) != 0) continue;
    std::istringstream ls(line.substr(key.size() + 2));
    double x;
    v.clear();
    while (ls >> x) v.push_back(x);
    return v.size() == 2;
  }
  return false;
}

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && std::strcmp(argv[2], "--m2") == 0)) {
    std::fprintf(stderr, "usage: %s OUTPUT_FILE [--m2 X]\n", argv[0]);
    return 2;
  }
  std::ifstream f(argv[1]);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string out = ss.str();
  std::vector<double> q, qd, qdd, tau;
  if (!read_vector(out, "q", q) || !read_vector(out, "qd", qd) || !read_vector(out, "qdd", qdd) ||
      !read_vector(out, "tau", tau)) {
    std::fprintf(stderr, "check_planar2: cannot read q, qd, qdd, tau from:\n%s\n", out.c_str());
    return 1;
  }
  const double l1 = 1.0, lc1 = 0.5, lc2 = 0.4, m1 = 2.0, I1 = 0.2, I2 = 0.1, g = 9.81;
  const double m2 = argc == 4 ? std::atof(argv[3]) : 1.5;
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double M11 = I1 + m1 * lc1 * lc1 + I2 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
  const double M12 = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
  const double M22 = I2 + m2 * lc2 * lc2;
  const double h = m2 * l1 * lc2 * s2;
  const double g1 = (m1 * lc1 + m2 * l1) * g * std::cos(q[0]) + m2 * lc2 * g * std::cos(q[0] + q[1]);
  const double g2 = m2 * lc2 * g * std::cos(q[0] + q[1]);
  const double expected[2] = {M11 * qdd[0] + M12 * qdd[1] - h * (2 * qd[0] * qd[1] + qd[1] * qd[1]) + g1,
                              M12 * qdd[0] + M22 * qdd[1] + h * qd[0] * qd[0] + g2};
  bool ok = true;
  for (int i = 0; i < 2; ++i) {
    const double err = std::abs(tau[i] - expected[i]) / std::max(1.0, std::abs(expected[i]));
    std::printf("tau%d: consumer %.15g, hand formula %.15g, relative error %.2e\n", i + 1, tau[i], expected[i], err);
    ok = ok && err < 1e-12;
  }
  std::printf("%s\n", ok ? "consumer output matches the hand-computed planar formula" : "MISMATCH");
  return ok ? 0 : 1;
}
