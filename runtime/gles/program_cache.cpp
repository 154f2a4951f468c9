#include "jcf/gles/program_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <span>
#include <vector>

#include "jcf/fileio/atomic_write.h"
#include "jcf/fileio/read_file.h"

namespace jcf::gles {
namespace {

// Entry layout (little-endian): magic "JCFPBIN1", u64 key check, u32 binary format,
// u32 binary length, binary bytes. The key check guards against a hash collision in the name.
constexpr char kMagic[8] = {'J', 'C', 'F', 'P', 'B', 'I', 'N', '1'};
constexpr std::size_t kHeaderSize = 8 + 8 + 4 + 4;
constexpr std::uint32_t kMaxBinaryBytes = 64u << 20;

// FNV-1a 64 over the parts with a separator; two offsets give two independent-enough hashes,
// one names the file and the other is checked inside it.
std::uint64_t fnv1a(std::uint64_t hash, std::string_view text) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  hash ^= 0xff;  // separator: ("ab", "c") and ("a", "bc") differ
  return hash * 0x100000001b3ull;
}

std::uint64_t keyHash(std::uint64_t seed, std::string_view driver, std::string_view vs,
                      std::string_view fs) {
  return fnv1a(fnv1a(fnv1a(seed, driver), vs), fs);
}

constexpr std::uint64_t kNameSeed = 0xcbf29ce484222325ull;
constexpr std::uint64_t kCheckSeed = 0x84222325cbf29ce4ull;

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void putU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::uint64_t getLe(const std::string& in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(in[at + static_cast<std::size_t>(i)]);
  return v;
}

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// A missing entry, or one that is a directory, FIFO, device or larger than any binary, is a
// miss: never an exception, a hang or an endless read.
bool readFile(const std::string& path, std::string& out) {
  return fileio::readFileLimited(path, kHeaderSize + kMaxBinaryBytes, out).empty();
}

}  // namespace

ProgramBinaryCache::ProgramBinaryCache(std::string directory) : directory_(std::move(directory)) {
  driverIdentity_ =
      glString(GL_VENDOR) + "\n" + glString(GL_RENDERER) + "\n" + glString(GL_VERSION);
  glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &binaryFormats_);
}

std::string ProgramBinaryCache::entryPath(std::string_view vs, std::string_view fs) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.glbin",
                static_cast<unsigned long long>(keyHash(kNameSeed, driverIdentity_, vs, fs)));
  return (std::filesystem::path(directory_) / name).string();
}

ProgramBuild ProgramBinaryCache::build(std::string_view vs, std::string_view fs) {
  if (binaryFormats_ <= 0) {
    ++stats_.compiled;
    return buildProgram(vs, fs);
  }
  const std::string path = entryPath(vs, fs);
  const std::uint64_t check = keyHash(kCheckSeed, driverIdentity_, vs, fs);

  std::string entry;
  if (readFile(path, entry)) {
    const bool wellFormed =
        entry.size() >= kHeaderSize && std::memcmp(entry.data(), kMagic, sizeof kMagic) == 0 &&
        getLe(entry, 8, 8) == check && getLe(entry, 20, 4) == entry.size() - kHeaderSize;
    if (wellFormed) {
      const GLuint program = glCreateProgram();
      glProgramBinary(program, static_cast<GLenum>(getLe(entry, 16, 4)), entry.data() + kHeaderSize,
                      static_cast<GLsizei>(entry.size() - kHeaderSize));
      GLint status = GL_FALSE;
      glGetProgramiv(program, GL_LINK_STATUS, &status);
      while (glGetError() != GL_NO_ERROR) {
      }  // GL_INVALID_ENUM for a format this driver no longer has: handled as refused
      if (status == GL_TRUE) {
        ++stats_.loaded;
        return {program, "", true};
      }
      glDeleteProgram(program);
    }
    ++stats_.refused;
  }

  ++stats_.compiled;
  ProgramBuild built = buildProgram(vs, fs, /*retrievableBinary=*/true);
  if (!built.ok) return built;

  GLint length = 0;
  glGetProgramiv(built.program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0 || static_cast<std::uint32_t>(length) > kMaxBinaryBytes) {
    stats_.lastWriteError = "driver gave no program binary";
    return built;
  }
  std::vector<char> binary(static_cast<std::size_t>(length));
  GLsizei written = 0;
  GLenum format = 0;
  glGetProgramBinary(built.program, length, &written, &format, binary.data());
  if (written <= 0) {
    stats_.lastWriteError = "glGetProgramBinary returned nothing";
    return built;
  }
  std::string out(kMagic, sizeof kMagic);
  putU64(out, check);
  putU32(out, format);
  putU32(out, static_cast<std::uint32_t>(written));
  out.append(binary.data(), static_cast<std::size_t>(written));

  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  // Atomic and safe against concurrent apps storing the same entry (jcf/fileio).
  std::string error = fileio::writeFileAtomically(
      path, std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()));
  if (!error.empty()) {
    stats_.lastWriteError = error;
    return built;
  }
  ++stats_.stored;
  return built;
}

}  // namespace jcf::gles
