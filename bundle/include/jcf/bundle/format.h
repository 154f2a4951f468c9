#pragma once
// Layout constants of the bundle file (docs/bundle.md has the byte-by-byte description). Shared
// by the writer, the reader and tools that inspect bundles.

#include <array>
#include <cstddef>
#include <cstdint>

namespace jcf::bundle::format {

// Fixed part of the header; the compiler version string follows at kHeaderVersionText.
inline constexpr std::size_t kHeaderMagic = 0;           // 8 bytes "JCFBNDL\0"
inline constexpr std::size_t kHeaderFormatVersion = 8;   // u32
inline constexpr std::size_t kHeaderSize = 12;           // u32, bytes up to the section table
inline constexpr std::size_t kHeaderSectionCount = 16;   // u32
inline constexpr std::size_t kHeaderFlags = 20;          // u32, must be 0
inline constexpr std::size_t kHeaderVersionLength = 24;  // u32 byte length of the version text
inline constexpr std::size_t kHeaderVersionText = 28;    // bytes, then zero padding to 4
inline constexpr std::size_t kHeaderFixedSize = 28;
// After the padded version text: 32-byte SHA-256 of the source, then the u32 header CRC.
inline constexpr std::size_t kHashSize = 32;

inline constexpr std::size_t kSectionEntrySize = 16;  // tag[4], u32 offset, u32 size, u32 crc
inline constexpr std::size_t kAlignment = 4;

using Tag = std::array<char, 4>;
inline constexpr Tag kMeta{'M', 'E', 'T', 'A'};
inline constexpr Tag kCamera{'C', 'A', 'M', 'R'};
inline constexpr Tag kLights{'L', 'G', 'H', 'T'};
inline constexpr Tag kTargets{'T', 'R', 'G', 'T'};
inline constexpr Tag kPrograms{'P', 'R', 'O', 'G'};
inline constexpr Tag kPasses{'P', 'A', 'S', 'S'};
inline constexpr Tag kNoise{'N', 'O', 'I', 'S'};

// Every section this version writes, in the order it writes them (visitSections in fields.h);
// all are required.
inline constexpr std::array<Tag, 7> kRequiredSections{kMeta,     kCamera, kLights, kTargets,
                                                      kPrograms, kPasses, kNoise};

// In the type it is given: std::size_t offsets in memory, std::uint64_t for a file's sizes (a
// 32-bit size_t on WebAssembly).
template <class Unsigned>
constexpr Unsigned alignUp(Unsigned n) {
  return (n + kAlignment - 1) / kAlignment * kAlignment;
}

}  // namespace jcf::bundle::format
