#pragma once
// Writing an output file so that no run, however it ends, leaves a partial, stale-tailed or
// foreign file behind, and no input is overwritten.
//
// The bytes go to a fresh temporary file in the destination's directory (an unnamed O_TMPFILE
// where the file system has it, else mkstemp: never a predictable name, never a symlink
// followed), are flushed to disk, and the temporary is renamed over the destination, then the
// directory is flushed. Concurrent writers to one path each rename a whole file of their own:
// the last rename wins and the file is always one of them, whole. On any failure the
// temporary is removed and the destination is untouched.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace jcf::fileio {

// "" or why `path` may not be written: it is a directory, a device, FIFO or socket, or the same
// file as one of `inputs` (same device and inode). Written for the user: what, and the fix.
std::string checkOutputPath(const std::string& path, std::span<const std::string> inputs = {});

// Durable: the file and the rename are flushed to disk before returning (outputs). Unflushed:
// no fsync, for a cache whose entries carry their own checksum, so that a file a crash left
// empty or torn is detected and rebuilt; readers still only ever see whole renamed files.
enum class Durability { Durable, Unflushed };

// Writes `bytes` to `path` as described above, after checkOutputPath. Returns "" or the error,
// naming the path and the system's reason (e.g. "No space left on device").
std::string writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes,
                                std::span<const std::string> inputs = {},
                                Durability durability = Durability::Durable);

}  // namespace jcf::fileio
