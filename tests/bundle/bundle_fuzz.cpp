// libFuzzer target over readBundle. Each input is read twice: as is (the checksums and layout
// checks) and with its checksums repaired (so mutations reach the section decoders and the
// validation). Besides "no crash, no sanitizer report, bounded memory" it checks the contract:
// a bundle exactly when no error, whatever reads back writes and re-reads identically, and
// checkExecutable answers (without crashing) for every bundle that reads.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/compare.h"
#include "jcf/bundle/executable.h"
#include "support.h"

namespace {

void check(std::span<const std::uint8_t> bytes) {
  jcf::bundle::ReadResult r = jcf::bundle::readBundle(bytes);
  if (r.bundle.has_value() == !r.error.empty()) __builtin_trap();
  if (!r.bundle) return;
  // Any well-formed bundle, however odd, gets an answer from the executability proof.
  (void)jcf::bundle::checkExecutable(*r.bundle);
  std::vector<std::uint8_t> again = jcf::bundle::writeBundle(*r.bundle);
  jcf::bundle::ReadResult r2 = jcf::bundle::readBundle(again);
  if (!r2.bundle) __builtin_trap();
  if (jcf::bundle::firstDifference(*r.bundle, *r2.bundle)) __builtin_trap();
  if (jcf::bundle::writeBundle(*r2.bundle) != again) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::span<const std::uint8_t> bytes(data, size);
  check(bytes);
  std::vector<std::uint8_t> repaired(bytes.begin(), bytes.end());
  jcf::bundle::testing::fixupChecksums(repaired);
  check(repaired);
  return 0;
}
