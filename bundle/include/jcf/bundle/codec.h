#pragma once
// Writing and reading bundle files. Nothing here throws: failures come back as error strings.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// Serializes `bundle` (format kFormatVersion, docs/bundle.md). Deterministic: equal bundles give
// byte-identical output. Does not validate (see validateBundle); returns an empty vector, which
// no reader accepts, only if a string, array or the whole file exceeds the format's 32-bit sizes.
std::vector<std::uint8_t> writeBundle(const Bundle& bundle);

struct ReadResult {
  std::optional<Bundle> bundle;  // set exactly when error is empty
  std::string error;             // what is wrong and where (byte offsets in the file)
};

// Parses and fully validates a bundle: magic, version, checksums, layout, every length and count
// against the bytes present (before allocating), enum and bool values, and validateBundle.
ReadResult readBundle(std::span<const std::uint8_t> bytes);

// Reads the file at `path` and parses it with readBundle; I/O failures are errors too.
ReadResult readBundleFile(const std::string& path);

// One Program in exactly the encoding a bundle's programs section gives each element (its field
// list), for stores of programs outside a bundle (jcfc's variant cache). No header, checksum or
// validation: the store checks its own integrity. Empty only past the format's 32-bit sizes.
std::vector<std::uint8_t> writeProgramRecord(const Program& program);

struct ProgramRecordResult {
  std::optional<Program> program;  // set exactly when error is empty
  std::string error;
};

// Decodes a writeProgramRecord record, bounds-checked; the bytes must hold exactly one record.
ProgramRecordResult readProgramRecord(std::span<const std::uint8_t> bytes);

}  // namespace jcf::bundle
