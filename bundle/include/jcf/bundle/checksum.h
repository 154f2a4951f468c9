#pragma once
// Checksums used by the bundle format, implemented by hand (the runtime links no zlib and no
// crypto library). Both are pure functions of their input bytes.

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace jcf::bundle {

// CRC-32 as in IEEE 802.3 / zlib / PNG: reflected, polynomial 0xEDB88320, initial value and
// final XOR 0xFFFFFFFF. crc32("123456789") == 0xCBF43926.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

// SHA-256 (FIPS 180-4). Used for the source JCF hash the bundle records.
std::array<std::uint8_t, 32> sha256(std::span<const std::uint8_t> bytes);

// Lowercase hex, two digits a byte (how digests and tokens are printed).
std::string hex(std::span<const std::uint8_t> bytes);

}  // namespace jcf::bundle
