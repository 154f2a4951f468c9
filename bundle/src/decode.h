#pragma once
// Decoding the section payloads into a Bundle (internal), driven by the field lists in
// jcf/bundle/fields.h.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "jcf/bundle/bundle.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle::detail {

// One section table entry, already checked against the file.
struct SectionEntry {
  format::Tag tag{};
  std::size_t offset = 0;
  std::size_t size = 0;
  std::uint32_t crc = 0;
};

// Decodes every section the field lists name from `file` into `b`; each must appear in
// `sections` exactly once (the caller checks). Returns "" or the first error, with section,
// element, field and file offset.
std::string decodeSections(std::span<const std::uint8_t> file,
                           std::span<const SectionEntry> sections, Bundle& b);

}  // namespace jcf::bundle::detail
