#pragma once
// What every fuzz target of dynreg asserts: a reader may refuse its input only with its own error
// type whose message starts with the file label and a colon ("fuzz.csv:12:3: ..." or, without a
// position, "fuzz.csv: ..."), so that a user is told which file; any other exception, crash,
// sanitizer report, leak (but one whose allocation passes through CLN: docs/robustness.md) or
// timeout is a bug (abort, which libFuzzer and the standalone runner both report with the input).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

namespace dynreg::fuzz {

[[noreturn]] inline void bug(const char* target, const char* kind, const char* what) {
  std::fprintf(stderr, "%s: %s: %s\n", target, kind, what);
  std::abort();
}

// Runs read(); a refusal must be an Error whose message starts with `label` and a colon.
template <class Error, class Read>
void expect_only_labelled_refusals(const char* target, const char* label, Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    const size_t n = std::strlen(label);
    if (std::strncmp(e.what(), label, n) != 0 || e.what()[n] != ':') bug(target, "a refusal without the file name", e.what());
  } catch (const std::exception& e) {
    bug(target, "unexpected exception (not the reader's error type)", e.what());
  } catch (...) {
    bug(target, "unexpected exception", "non-standard exception");
  }
}

}  // namespace dynreg::fuzz
