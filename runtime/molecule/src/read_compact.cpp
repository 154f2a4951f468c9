// The compact form (.jcfmol): "JCFMOL", u16 version, u32 atoms, u32 bonds, u8 bondsFromFile,
// 3 zero bytes, u32 name bytes, the name, then per atom u8 element and f32 x, y, z, then per
// bond u32 a, u32 b and u8 order; little-endian, nothing after. The reader holds the data to
// every invariant a text reader gives its molecule, so nothing downstream trusts the writer.
#include <cmath>
#include <cstring>
#include <string>

#include "jcf/molecule/compact.hpp"
#include "jcf/molecule/elements.hpp"
#include "text_util.hpp"

namespace jcf::molecule {
namespace {

constexpr std::string_view kMagic = "JCFMOL";
constexpr std::size_t kHeaderBytes = 6 + 2 + 4 + 4 + 1 + 3 + 4;
constexpr std::size_t kAtomBytes = 1 + 3 * 4;
constexpr std::size_t kBondBytes = 4 + 4 + 1;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void putF32(std::vector<std::uint8_t>& out, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  putU32(out, bits);
}

class Cursor {
 public:
  explicit Cursor(std::string_view data) : data_(data) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(data_[at_++]); }
  std::uint16_t u16() {
    const std::uint16_t v = static_cast<std::uint16_t>(u8() | (u8() << 8));
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
    return v;
  }
  float f32() {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  std::string_view bytes(std::size_t n) {
    const std::string_view s = data_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  std::string_view data_;
  std::size_t at_ = 0;
};

ReadResult failAt(const std::string& file, const std::string& what) {
  ReadResult r;
  r.error = file + ": " + what + " (a .jcfmol file is written by jcfc serve; fetch it again)";
  return r;
}

// Bonds in range, a < b, strictly increasing by (a, b), orders 1-4.
std::string bondError(const std::vector<Bond>& bonds, std::size_t atoms) {
  for (std::size_t i = 0; i < bonds.size(); ++i) {
    const Bond& b = bonds[i];
    if (b.a >= b.b || b.b >= atoms)
      return "bond " + std::to_string(i) + " joins atoms " + std::to_string(b.a) + " and " +
             std::to_string(b.b) + " of " + std::to_string(atoms);
    if (i > 0 && (bonds[i - 1].a > b.a || (bonds[i - 1].a == b.a && bonds[i - 1].b >= b.b)))
      return "bond " + std::to_string(i) + " is out of order or repeated";
    if (b.order < 1 || b.order > kAromaticBond)
      return "bond " + std::to_string(i) + " has order " + std::to_string(b.order);
  }
  return {};
}

}  // namespace

std::vector<std::uint8_t> encodeCompact(const Molecule& m) {
  const std::string name = m.name.substr(0, kMaxCompactNameBytes);
  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  out.reserve(kHeaderBytes + name.size() + m.atoms.size() * kAtomBytes +
              m.bonds.size() * kBondBytes);
  out.push_back(static_cast<std::uint8_t>(kCompactVersion & 0xff));
  out.push_back(static_cast<std::uint8_t>(kCompactVersion >> 8));
  putU32(out, static_cast<std::uint32_t>(m.atoms.size()));
  putU32(out, static_cast<std::uint32_t>(m.bonds.size()));
  out.insert(out.end(), {static_cast<std::uint8_t>(m.bondsFromFile), 0, 0, 0});
  putU32(out, static_cast<std::uint32_t>(name.size()));
  out.insert(out.end(), name.begin(), name.end());
  for (const Atom& a : m.atoms) {
    out.push_back(a.element);
    putF32(out, a.x);
    putF32(out, a.y);
    putF32(out, a.z);
  }
  for (const Bond& b : m.bonds) {
    putU32(out, b.a);
    putU32(out, b.b);
    out.push_back(b.order);
  }
  return out;
}

namespace detail {

ReadResult readCompact(std::string_view data, const std::string& file) {
  if (data.size() < kHeaderBytes || data.substr(0, kMagic.size()) != kMagic)
    return failAt(file, "not a compact molecule (no JCFMOL header)");
  Cursor in(data.substr(kMagic.size()));
  if (const std::uint16_t version = in.u16(); version != kCompactVersion)
    return failAt(file, "compact molecule version " + std::to_string(version) +
                            "; this reader reads version " + std::to_string(kCompactVersion));
  const std::uint64_t atoms = in.u32(), bonds = in.u32();
  const std::uint8_t bondsFromFile = in.u8();
  const bool reservedZero = in.u8() == 0 && in.u8() == 0 && in.u8() == 0;
  const std::uint64_t nameBytes = in.u32();
  if (bondsFromFile > 1 || !reservedZero) return failAt(file, "malformed header");
  if (atoms == 0) return failAt(file, "no atoms");
  if (atoms > kMaxAtoms)
    return failAt(file, std::to_string(atoms) + " atoms, more than " + std::to_string(kMaxAtoms));
  if (bonds > atoms * kMaxBondsPerAtom)
    return failAt(file, std::to_string(bonds) + " bonds for " + std::to_string(atoms) + " atoms");
  if (nameBytes > kMaxCompactNameBytes) return failAt(file, "name longer than 4096 bytes");
  const std::uint64_t size = kHeaderBytes + nameBytes + atoms * kAtomBytes + bonds * kBondBytes;
  if (data.size() != size)
    return failAt(file, std::to_string(data.size()) + " bytes where the header announces " +
                            std::to_string(size));
  Molecule m;
  // Each count is bounded above, so it fits a 32-bit size_t (the browser build's).
  m.name = std::string(in.bytes(static_cast<std::size_t>(nameBytes)));
  m.bondsFromFile = bondsFromFile == 1;
  m.atoms.resize(static_cast<std::size_t>(atoms));
  for (std::size_t i = 0; i < m.atoms.size(); ++i) {
    Atom& a = m.atoms[i];
    a = {in.u8(), in.f32(), in.f32(), in.f32()};
    if (a.element > kMaxAtomicNumber)
      return failAt(
          file, "atom " + std::to_string(i) + " has atomic number " + std::to_string(a.element));
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z))
      return failAt(file, "atom " + std::to_string(i) + " has a non-finite coordinate");
  }
  m.bonds.resize(static_cast<std::size_t>(bonds));
  for (Bond& b : m.bonds) b = {in.u32(), in.u32(), in.u8()};
  if (std::string e = bondError(m.bonds, m.atoms.size()); !e.empty()) return failAt(file, e);
  ReadResult result;
  result.molecule = std::move(m);
  return result;
}

}  // namespace detail
}  // namespace jcf::molecule
