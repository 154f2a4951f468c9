#pragma once
// Reading an input file with a stated limit: only regular files (a directory, device, FIFO or
// socket gets a clear error instead of a hang or an endless read), never more than the limit
// into memory (checked before reading and while reading, in case the file grows).

#include <cstdint>
#include <string>

namespace jcf::fileio {

// Reads `path` into `out`. Returns "" or the problem, for the caller to put after the path: it
// cannot be opened ("cannot open: No such file or directory"), it is not a regular file, or it
// holds more than `maxBytes` ("is at least 5000000 bytes, more than the 4194304 allowed").
std::string readFileLimited(const std::string& path, std::uint64_t maxBytes, std::string& out);

}  // namespace jcf::fileio
