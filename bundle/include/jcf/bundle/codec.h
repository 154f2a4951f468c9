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

// The checks readBundle makes first, on the head of a file of `fileSize` bytes: magic, format
// version and flags (the first 28 bytes); then that the header and section table fit in the
// file, setting `headEnd` to where the table ends; and, once `head` reaches headEnd, that the
// table's last section ends the file. "" or the error readBundle would give first.
std::string checkBundleHead(std::span<const std::uint8_t> head, std::uint64_t fileSize,
                            std::uint64_t& headEnd);

// Reads the file at `path` and parses it with readBundle, reading no more than checkBundleHead
// allows; I/O failures are errors too. The error does not name the path: the caller does.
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
