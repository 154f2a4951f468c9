#pragma once
// Byte-level helpers for corrupting bundles on purpose (tests and the fuzz harness).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace jcf::bundle::testing {

struct SectionSpan {
  std::size_t entry = 0;   // offset of its section table entry
  std::size_t offset = 0;  // payload offset
  std::size_t size = 0;    // payload size
};

// Locates section `tag` through the section table; nullopt when absent or the table is broken.
std::optional<SectionSpan> findSection(const std::vector<std::uint8_t>& file, const char* tag);

// Recomputes every section CRC whose range lies in the file, then the header CRC, so a
// deliberate edit reaches the decoder instead of stopping at a checksum. Safe on any input.
void fixupChecksums(std::vector<std::uint8_t>& file);

void storeU32(std::vector<std::uint8_t>& file, std::size_t at, std::uint32_t v);
std::uint32_t loadU32(const std::vector<std::uint8_t>& file, std::size_t at);

struct RawSection {
  std::array<char, 4> tag{};
  std::vector<std::uint8_t> payload;
};

// Splits a well-formed file into its sections, and reassembles a file from sections (with the
// header of `like`), so tests can add, drop, reorder or extend sections.
std::vector<RawSection> splitSections(const std::vector<std::uint8_t>& file);
std::vector<std::uint8_t> assemble(const std::vector<std::uint8_t>& like,
                                   const std::vector<RawSection>& sections);

std::string hex(const std::vector<std::uint8_t>& bytes, std::size_t count);

}  // namespace jcf::bundle::testing
