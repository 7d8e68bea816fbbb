// Compiled into every executable and shared module of a sanitized build (DYNREG_SANITIZE, see
// cmake/DynregSanitize.cmake), so that build-time generation, ctest, the fuzzers and any tool run
// by hand behave alike without a hand-set environment. An ASAN_OPTIONS, UBSAN_OPTIONS or
// LSAN_OPTIONS set by the caller still adds to or overrides these.
//
// The one suppression: CLN (GiNaC's number library, not instrumented) allocates 26 bytes in a
// static initializer and never frees them, so every GiNaC program "leaks" them at exit. The
// allocation's stack has CLN's frames only (no symbols, no caller of ours), so the suppression
// names CLN's module. Matching by module would also hide a leak of ours whose stack passes
// through CLN, so the sanitized tests "robustness: dynreg generate <robot> gives generated/..."
// (tests/robustness/generate_compare.cmake) require that a whole generator run suppresses exactly
// one allocation of 26 bytes.

extern "C" {

const char* __asan_default_options() {
  return "detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1";
}

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

const char* __lsan_default_options() { return "print_suppressions=0"; }

const char* __lsan_default_suppressions() { return "leak:libcln.so\n"; }

}  // extern "C"
