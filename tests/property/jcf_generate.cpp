// jcf_generate SEED: prints the property test's random valid JCF for SEED, for tests outside C++
// (tests/traffic/trace_agreement_test.py compiles and traces a sample of them).
#include <charconv>
#include <cstdio>
#include <string_view>

#include "jcf_generator.h"

int main(int argc, char** argv) {
  std::uint64_t seed = 0;
  const std::string_view arg = argc == 2 ? argv[1] : "";
  if (arg.empty() || std::from_chars(arg.data(), arg.data() + arg.size(), seed).ec != std::errc{}) {
    std::fprintf(stderr, "usage: jcf_generate SEED (an unsigned integer)\n");
    return 2;
  }
  std::printf("%s\n", jcf::property::generateJcf(seed).dump(2).c_str());
  return 0;
}
