#include "serve/lan_address.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <cerrno>
#include <cstring>

namespace jcf::serve {

std::string lanAddress(std::string& error) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) {
    error = std::string("cannot list the network interfaces (") + std::strerror(errno) +
            "); give --bind ADDR";
    return {};
  }
  std::string found;
  for (const ifaddrs* i = list; i && found.empty(); i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    if (!(i->ifa_flags & IFF_UP) || (i->ifa_flags & IFF_LOOPBACK)) continue;
    char text[INET_ADDRSTRLEN] = "";
    const auto* address = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if (::inet_ntop(AF_INET, &address->sin_addr, text, sizeof text)) found = text;
  }
  ::freeifaddrs(list);
  if (found.empty())
    error =
        "no network interface is up with an IPv4 address (no Wi-Fi or Ethernet?); "
        "give --bind ADDR";
  return found;
}

bool isIpv4Address(const std::string& text) {
  in_addr address{};
  return ::inet_pton(AF_INET, text.c_str(), &address) == 1;
}

}  // namespace jcf::serve
