#include "serve/access_token.h"

#include <sys/random.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "jcf/bundle/checksum.h"

namespace jcf::serve {

std::string newAccessToken(std::string& error) {
  std::uint8_t bytes[kAccessTokenBytes];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = std::string("no random bytes from the OS (getrandom: ") + std::strerror(errno) + ")";
      return {};
    }
    got += static_cast<std::size_t>(n);
  }
  return bundle::hex(bytes);
}

bool constantTimeEquals(std::string_view a, std::string_view b) {
  // Every byte of b is compared, against a's or against a zero past a's end.
  unsigned difference = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    difference |= x ^ static_cast<unsigned char>(b[i]);
  }
  return difference == 0;
}

bool pathCarriesToken(std::string_view path, std::string_view token) {
  if (path.empty() || path[0] != '/') return false;
  const std::string_view segment = path.substr(1, path.find('/', 1) - 1);
  return constantTimeEquals(segment, token);
}

}  // namespace jcf::serve
