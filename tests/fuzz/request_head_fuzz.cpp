// Fuzz target for jcfc serve's request head scanner (compiler/serve/request_head.h): any bytes,
// fed in two pieces split where the first byte says. Checks what the server relies on: what is
// stored stays within the limits until the head is complete, the verdict never goes back to
// Incomplete, and the same bytes give the same verdict however they are split.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "serve/request_head.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using jcf::serve::HeadVerdict;
  using jcf::serve::RequestHeadScanner;
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::size_t split = data[0] % (bytes.size() + 1);
  RequestHeadScanner pieces;
  const HeadVerdict first = pieces.feed(bytes.substr(0, split));
  const HeadVerdict both = pieces.feed(bytes.substr(split));
  RequestHeadScanner whole;
  const HeadVerdict once = whole.feed(bytes);
  if (first.state != HeadVerdict::State::Incomplete && both.state != first.state) std::abort();
  if (both.state != once.state || both.status != once.status || both.end != once.end) std::abort();
  const jcf::serve::HeadLimits limits;
  const std::size_t bound = limits.requestLine + limits.headerBytes + 1;
  if (once.state != HeadVerdict::State::Complete && whole.received().size() > bound) std::abort();
  if (once.state == HeadVerdict::State::Complete &&
      (once.end == 0 || once.end > whole.received().size() ||
       whole.received()[once.end - 1] != '\n'))
    std::abort();
  return 0;
}
