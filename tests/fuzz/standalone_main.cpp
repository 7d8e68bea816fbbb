// Runs a fuzz target on files given on the command line, without libFuzzer: its seeds and kept
// findings run this way under ctest (tests/fuzz/CMakeLists.txt) with any compiler. Each input
// gets 60 s (SIGALRM ends the process): a hang fails fast instead of at the ctest timeout.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT...\n", argv[0]);
    return 2;
  }
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot open\n", argv[i]);
      return 2;
    }
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "running %s (%zu bytes)\n", argv[i], s.size());
    alarm(60);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    alarm(0);
  }
  std::fprintf(stderr, "%d input(s) ok\n", argc - 1);
  return 0;
}
