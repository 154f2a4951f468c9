#pragma once
// The address `jcfc serve --lan` binds when no --bind is given: the machine's own IPv4 address
// on its first network interface that is up and not loopback (the one a phone on the same
// Wi-Fi reaches).

#include <string>

namespace jcf::serve {

// The dotted address, or "" with `error` saying why and what to give instead.
std::string lanAddress(std::string& error);

// Whether `text` is a dotted IPv4 address (inet_pton).
bool isIpv4Address(const std::string& text);

}  // namespace jcf::serve
