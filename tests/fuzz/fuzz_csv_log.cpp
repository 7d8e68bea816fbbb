// libFuzzer target for the CSV log reader of `dynreg identify`: read_csv_text, then the joint log
// of a 2-joint arm from it, with torques and, where no torque is logged, with motor currents and
// drive gains; and the same text as a headerless controller log (columns by index, corrupted rows
// skipped) through the preparation (trim, gaps, resampling: log_preparation.hpp). A refusal must be a DataError naming the file ("fuzz.csv:..."): fuzz_target.hpp.
// Built by tests/fuzz/CMakeLists.txt (DYNREG_FUZZ, clang), run by scripts/fuzz.sh.
#include "csv_log.hpp"
#include "log_preparation.hpp"
#include "fuzz_target.hpp"

#include <cstdint>
#include <string>

using namespace dynreg::ident;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dynreg::fuzz::expect_only_labelled_refusals<DataError>("fuzz_csv_log", "fuzz.csv", [&] {
    const CsvTable table = read_csv_text(text, "fuzz.csv");
    const JointLog log = joint_log(table, 2, {}, {2.0, 3.0});
    // What the reader promises its users: one time stamp per row of q and tau, all finite.
    if (log.t.size() != log.q.rows() || log.t.size() != log.tau.rows() || !log.q.allFinite() || !log.tau.allFinite())
      dynreg::fuzz::bug("fuzz_csv_log", "inconsistent log", "sizes differ or a value is not finite");
  });
  dynreg::fuzz::expect_only_labelled_refusals<DataError>("fuzz_csv_log", "fuzz.csv", [&] {
    CsvOptions opt;
    opt.header = false, opt.skip_bad_rows = true;
    const JointLog log = joint_log(read_csv_text(text, "fuzz.csv", opt), 2, parse_column_map("t=1,q=2-3,tau=4-5"), {}, true);
    PreparationSettings st;
    st.trim_margin = 0.05;
    const PreparedLog p = prepare_log(log, st);
    for (const JointLog& s : p.segments)
      if (s.t.size() != s.q.rows() || s.t.size() != s.tau.rows() || !s.q.allFinite() || !s.tau.allFinite())
        dynreg::fuzz::bug("fuzz_csv_log", "inconsistent prepared segment", "sizes differ or a value is not finite");
  });
  return 0;
}
