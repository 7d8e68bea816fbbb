// The paper's hand-written SMART-3 regressor, entry by entry.
//
// Every entry carries, in a comment, the OCR line(s) of shared/paper/paper-scan.txt it was read
// from (line numbers of that file), so that a reviewer can hold the code against the scan.
// Glyph readings follow shared/paper/reading-notes.md; the reading choices made for this block
// are listed in docs/errata.md. Where the printed entry disagrees with the derivation (an
// erratum, see smart3_errata below) both forms are written out and `printed` selects.
//
// Local names: sgi = sigma_i, sdi = sigma-dot_i, qdi = q-dot_i, s2 = sin q2, c23 = cos(q2+q3).
#include "paper/smart3_paper.hpp"

#include <cmath>

namespace dynreg::paper {

namespace {
constexpr int ix(int row, int col) { return 16 * (row - 1) + (col - 1); }
}  // namespace

void smart3_regressor(const Smart3Constants& k, const double q[3], const double qd[3], const double sigma[3],
                      const double sigmad[3], double Y[48], Form form) {
  const bool printed = (form == Form::as_printed);
  const double a2 = k.a2, g = k.g, kr3 = k.kr3;
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s3 = std::sin(q[2]), c3 = std::cos(q[2]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double qd1 = qd[0], qd2 = qd[1], qd3 = qd[2];
  const double sg1 = sigma[0], sg2 = sigma[1], sg3 = sigma[2];
  const double sd1 = sigmad[0], sd2 = sigmad[1], sd3 = sigmad[2];

  for (int i = 0; i < 48; ++i) Y[i] = 0.0;

  // ---------------------------------------------------------------- row 1 (scan lines 426-445)
  // L426 "Y11 =0d1"
  Y[ix(1, 1)] = sd1;
  // L427 "Yi2=0"
  Y[ix(1, 2)] = 0.0;
  // L428 "Y13 = (0261 + 0142)c282 + G183"
  Y[ix(1, 3)] = (sg2 * qd1 + sg1 * qd2) * c2 * s2 + sd1 * s2 * s2;
  // L429 "Y1,4 = —0242cy — G252"
  Y[ix(1, 4)] = -sg2 * qd2 * c2 - sd2 * s2;
  // L430 "15=0"
  Y[ix(1, 5)] = 0.0;
  // L431 "Yi6 = 61833 + ((02 + 03)dn"
  // L432 "+01(d2 + d3)) s23cos"
  Y[ix(1, 6)] = sd1 * s23 * s23 + ((sg2 + sg3) * qd1 + sg1 * (qd2 + qd3)) * s23 * c23;
  // L433 "iz=0"
  Y[ix(1, 7)] = 0.0;
  // L434 "Y18 = (0142 + 0261)(G — s3) + 201282"
  Y[ix(1, 8)] = (sg1 * qd2 + sg2 * qd1) * (c2 * c2 - s2 * s2) + 2.0 * sd1 * c2 * s2;
  // L435 "Y19 = —02c2 + 02d252"
  Y[ix(1, 9)] = -sd2 * c2 + sg2 * qd2 * s2;
  // L436 "Yi1,10 = 2a361¢2¢23 — a2(03¢1 + 0143)c2 823"
  // L437 "— a2(02¢1 + 01d2)(c232 + C2523)"
  Y[ix(1, 10)] = 2.0 * a2 * sd1 * c2 * c23 - a2 * (sg3 * qd1 + sg1 * qd3) * c2 * s23 -
                 a2 * (sg2 * qd1 + sg1 * qd2) * (c23 * s2 + c2 * s23);
  // L438 "Y111 = az(02G1 + 0142)(c2c23 — 82823)"
  // L439 "+ az(03¢1 + 0143)c2ca3 + 2026102833"
  // ERRATUM (1,11): the last term is printed 2 a2 sigd1 c2 s23^2 ("833" = s23^2 everywhere else
  // in the block); the derivation gives 2 a2 sigd1 c2 s23.
  Y[ix(1, 11)] = a2 * (sg2 * qd1 + sg1 * qd2) * (c2 * c23 - s2 * s23) + a2 * (sg3 * qd1 + sg1 * qd3) * c2 * c23 +
                 (printed ? 2.0 * a2 * sd1 * c2 * s23 * s23 : 2.0 * a2 * sd1 * c2 * s23);
  // L440 "Y112 = —(02 + 03)(d3 + Ga)caz — (02 + 53) 323"
  Y[ix(1, 12)] = -(sg2 + sg3) * (qd3 + qd2) * c23 - (sd2 + sd3) * s23;
  // L441 "Y113 = —((02 + 03)d1 + 01(d2 + 43)) (33 — 833)"
  // L442 "— 20123823"
  Y[ix(1, 13)] = -((sg2 + sg3) * qd1 + sg1 * (qd2 + qd3)) * (c23 * c23 - s23 * s23) - 2.0 * sd1 * c23 * s23;
  // L443 "Y14 =0"
  Y[ix(1, 14)] = 0.0;
  // L444 "Y115 = (02 + 63)c23 — (02 + 03)(d2 + §3)s23"
  Y[ix(1, 15)] = (sd2 + sd3) * c23 - (sg2 + sg3) * (qd2 + qd3) * s23;
  // L445 "Y116 =0"
  Y[ix(1, 16)] = 0.0;

  // ---------------------------------------------------------------- row 2 (scan lines 449-480)
  // L449 "Yg,l =0"
  Y[ix(2, 1)] = 0.0;
  // L451 "Y22 = —gc2"
  Y[ix(2, 2)] = -g * c2;
  // L453 "Ya3 = —011282"
  Y[ix(2, 3)] = -sg1 * qd1 * c2 * s2;
  // L455 "Y4 = 01382"
  // ERRATUM (2,4): printed without the minus sign; the derivation (and the symmetry of B against
  // Y1,4) gives -sigd1 s2.
  Y[ix(2, 4)] = printed ? sd1 * s2 : -sd1 * s2;
  // L457 "Yo5 =02"
  Y[ix(2, 5)] = sd2;
  // L459 "Y26 = —01G1823C23"
  Y[ix(2, 6)] = -sg1 * qd1 * s23 * c23;
  // L461 "Yo = gs2"
  Y[ix(2, 7)] = g * s2;
  // L463 "Ya,8 = 0161 (5 — c3)"
  Y[ix(2, 8)] = sg1 * qd1 * (s2 * s2 - c2 * c2);
  // L465 "Y2,9 = —01C2"
  Y[ix(2, 9)] = -sd1 * c2;
  // L467 "Y210 = a2(2632 + d3)c3 + a201G1(co382 + c2823)"
  // L469 "— a3 (0243 + 03(da + ds)) 83 — geas"
  Y[ix(2, 10)] = a2 * (2.0 * sd2 + sd3) * c3 + a2 * sg1 * qd1 * (c23 * s2 + c2 * s23) -
                 a2 * (sg2 * qd3 + sg3 * (qd2 + qd3)) * s3 - g * c23;
  // L470 "Y2,11 = az(03(d2 + ds) + 0243)cs"
  // L472 "+ a2(262 + 63)s3"
  // L474 "— az01G1(c2ca3 — 32323) + 9523"
  // ERRATUM (2,11): the gravity term is printed +g s23; the derivation gives -g s23.
  Y[ix(2, 11)] = a2 * (sg3 * (qd2 + qd3) + sg2 * qd3) * c3 + a2 * (2.0 * sd2 + sd3) * s3 -
                 a2 * sg1 * qd1 * (c2 * c23 - s2 * s23) + (printed ? g * s23 : -g * s23);
  // L475 "Y312 = —d1323"   (the label is Y2,12, see the reading notes)
  Y[ix(2, 12)] = -sd1 * s23;
  // L476 "Y213 = —0141(835 — 33)"
  Y[ix(2, 13)] = -sg1 * qd1 * (s23 * s23 - c23 * c23);
  // L477 "Y214 =02+ 03"
  Y[ix(2, 14)] = sd2 + sd3;
  // L479 "Y515 = d1c23"    (the label is Y2,15)
  Y[ix(2, 15)] = sd1 * c23;
  // L480 "Y216 = d3kr3"
  Y[ix(2, 16)] = sd3 * kr3;

  // ---------------------------------------------------------------- row 3 (scan lines 481-500)
  // L481 "Y51 =0"          (the label is Y3,1)
  Y[ix(3, 1)] = 0.0;
  // L482 "Y32=0"
  Y[ix(3, 2)] = 0.0;
  // L483 "Y33 =0"
  Y[ix(3, 3)] = 0.0;
  // L484 "Y34=0"
  Y[ix(3, 4)] = 0.0;
  // L485 "Y35 =0"
  Y[ix(3, 5)] = 0.0;
  // L486 "Y36 = —0141823C23"
  Y[ix(3, 6)] = -sg1 * qd1 * s23 * c23;
  // L487 "Y37=0"
  Y[ix(3, 7)] = 0.0;
  // L488 "Y38 =0"
  Y[ix(3, 8)] = 0.0;
  // L489 "Yz39=0"
  Y[ix(3, 9)] = 0.0;
  // L491 "Y310 = aa(d2c3 + 024283 + 01G1C2823) — gcas"
  Y[ix(3, 10)] = a2 * (sd2 * c3 + sg2 * qd2 * s3 + sg1 * qd1 * c2 * s23) - g * c23;
  // L492 "Y311 = —az(02q2c3 + 01g1Cc2C23 — 0283) + 9823"
  // ERRATUM (3,11): the gravity term is printed +g s23; the derivation gives -g s23.
  Y[ix(3, 11)] = -a2 * (sg2 * qd2 * c3 + sg1 * qd1 * c2 * c23 - sd2 * s3) + (printed ? g * s23 : -g * s23);
  // L493 "Y312 = —61823"
  Y[ix(3, 12)] = -sd1 * s23;
  // L495 "Y313 = —0141(833 — C33)"
  Y[ix(3, 13)] = -sg1 * qd1 * (s23 * s23 - c23 * c23);
  // L496 "Ya,14 =02 + 03"
  Y[ix(3, 14)] = sd2 + sd3;
  // L498 "Y315 = d1c23"
  Y[ix(3, 15)] = sd1 * c23;
  // L500 "Y316 = kr3(03 + d3kr3)"
  // ERRATUM (3,16): printed kr3 (sigd3 + sigd3 kr3); the derivation (rotor 3 rides on link 2)
  // gives kr3 (sigd2 + kr3 sigd3).
  Y[ix(3, 16)] = printed ? kr3 * (sd3 + sd3 * kr3) : kr3 * (sd2 + kr3 * sd3);
}

void smart3_base_parameters(const Smart3Constants& k, const double theta[33], double pi[16]) {
  auto t = [theta](int link, Smart3StdIndex p) { return theta[smart3_theta_index(link, p)]; };
  const double a2 = k.a2;
  const double Im1 = theta[smart3_theta_rotor_index(1)];
  const double Im2 = theta[smart3_theta_rotor_index(2)];
  const double Im3 = theta[smart3_theta_rotor_index(3)];
  const double m3 = t(3, kM);
  // scan lines 405-421, cleaned in reading-notes.md
  pi[0] = t(1, kIyy) + t(2, kIyy) + t(3, kIzz) + a2 * a2 * m3 + k.kr1 * k.kr1 * Im1;  // pi1
  pi[1] = t(2, kMx) + a2 * m3;                                                         // pi2
  pi[2] = t(2, kIxx) - t(2, kIyy) - a2 * a2 * m3;                                      // pi3
  pi[3] = t(2, kIxz) - a2 * t(3, kMy);                                                 // pi4
  pi[4] = t(2, kIzz) + k.kr2 * k.kr2 * Im2 + a2 * a2 * m3;                             // pi5
  pi[5] = t(3, kIxx) - t(3, kIzz);                                                     // pi6
  pi[6] = t(2, kMy);                                                                   // pi7
  pi[7] = t(2, kIxy);                                                                  // pi8
  pi[8] = t(2, kIyz);                                                                  // pi9
  pi[9] = t(3, kMx);                                                                   // pi10
  pi[10] = t(3, kMz);                                                                  // pi11
  pi[11] = t(3, kIxy);                                                                 // pi12
  pi[12] = t(3, kIxz);                                                                 // pi13
  pi[13] = t(3, kIyy);                                                                 // pi14
  pi[14] = t(3, kIyz);                                                                 // pi15
  pi[15] = Im3;                                                                        // pi16
}

// clang-format off
const Erratum smart3_errata[] = {
  {1, 11,
   "a2*(sig2*qd1 + sig1*qd2)*(c2*c23 - s2*s23) + a2*(sig3*qd1 + sig1*qd3)*c2*c23 + 2*a2*sigd1*c2*s23^2",
   "a2*(sig2*qd1 + sig1*qd2)*(c2*c23 - s2*s23) + a2*(sig3*qd1 + sig1*qd3)*c2*c23 + 2*a2*sigd1*c2*s23",
   "[printed error, very probably not OCR] The sigd1 coefficient is B11's pi11 part, 2*a2*c2*s23 (first moment "
   "m3*lC3z about o2, arm a2*c2 from the axis z0). The entry's own Christoffel terms are "
   "(1/2)d/dq2 and (1/2)d/dq3 of 2*a2*c2*s23, so the printed square contradicts the rest of the "
   "entry. The OCR group '833' reads s23^2 in the three other places it occurs (Y1,6, Y1,13, "
   "Y3,13; '835' in Y2,13), while s23 is always '823'/'323'/'523'/'s23'. Y*pi != B*sigd + C*sigma + g at random states "
   "(tau1 differs by 2*a2*pi11*c2*(s23^2 - s23)*sigd1)."},
  {2, 4,
   "sigd1*s2",
   "-sigd1*s2",
   "[printed sign, or a minus lost by the OCR: undecidable] Y2,4 is B21's pi4 part, which must "
   "equal B12's pi4 part; Y1,4 = -sig2*qd2*c2 - sigd2*s2 gives B12 = -s2*pi4, the printed entry "
   "gives B21 = +s2*pi4 (B not symmetric). Derivation: B12 contains -(I2xz - a2*m3*lC3y)*s2. The "
   "scan line 'Y4 = 01382' is damaged (label lost '2,', stray '3'); every other leading minus of "
   "the block survived the OCR, so a misprint is likelier, but a dropped minus cannot be ruled out."},
  {2, 11,
   "a2*(sig3*(qd2 + qd3) + sig2*qd3)*c3 + a2*(2*sigd2 + sigd3)*s3 - a2*sig1*qd1*(c2*c23 - s2*s23) + g*s23",
   "a2*(sig3*(qd2 + qd3) + sig2*qd3)*c3 + a2*(2*sigd2 + sigd3)*s3 - a2*sig1*qd1*(c2*c23 - s2*s23) - g*s23",
   "[printed sign error, not OCR] Gravity: U contains g*m3*lC3z*(z0.z3) = g*pi11*c23, so "
   "dU/dq2 = -g*pi11*s23. The non-gravity terms of the same entry (a2*(2*sigd2+sigd3)*s3 from "
   "B22 = ... + 2*a2*pi11*s3) fix the sign of lC3z as alpha3 = +pi/2 does, so no frame convention "
   "makes '+g*s23' consistent with them; the pi10 gravity term '-g*c23' printed next to it is "
   "right. The same '+' is printed in Y3,11, and the OCR keeps the '-' of '- gc23' on the "
   "neighbouring lines. Y*pi != tau at random states (static torque off by 2*g*pi11*s23)."},
  {3, 11,
   "-a2*(sig2*qd2*c3 + sig1*qd1*c2*c23 - sigd2*s3) + g*s23",
   "-a2*(sig2*qd2*c3 + sig1*qd1*c2*c23 - sigd2*s3) - g*s23",
   "[printed sign error, not OCR] Same gravity term as Y2,11: dU/dq3 = -g*pi11*s23 with "
   "U containing g*pi11*c23; the entry's sigd2*s3 term (B32 = ... + a2*pi11*s3) fixes the sign of "
   "lC3z. The printed '+' repeats the one in Y2,11. Y*pi != tau at random states."},
  {3, 16,
   "kr3*(sigd3 + sigd3*kr3)",
   "kr3*(sigd2 + kr3*sigd3)",
   "[printed error (wrong index), very probably not OCR] Rotor 3 rides on link 2 (angular velocity "
   "qd2 about z2) and spins at kr3*qd3 relative to it: its extra kinetic energy "
   "(1/2)*Im3*[(qd2 + kr3*qd3)^2 - qd2^2] gives B23 = kr3*pi16 and B33 = kr3^2*pi16. Y2,16 = "
   "kr3*sigd3 (printed, correct) says B23 = kr3*pi16; the printed Y3,16 says B32 = 0 and "
   "B33 = kr3*(1 + kr3)*pi16: B not symmetric. Shape rule: '03' can only be a sigma-dot; it reads "
   "index 3 on every other line of the block ('02 + 03' in Y2,14, Y3,14), so the index is printed."},
};
// clang-format on
const int smart3_errata_count = static_cast<int>(sizeof(smart3_errata) / sizeof(smart3_errata[0]));

}  // namespace dynreg::paper
