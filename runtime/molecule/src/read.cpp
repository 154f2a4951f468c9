// Format dispatch, file reading and the helpers shared by the readers.
#include <algorithm>
#include <cstdio>
#include <string>

#include "jcf/fileio/read_file.h"
#include "jcf/molecule/elements.hpp"
#include "jcf/molecule/molecule.hpp"
#include "text_util.hpp"

namespace jcf::molecule {
namespace detail {

std::string stemOf(const std::string& path) {
  std::size_t slash = path.find_last_of("/\\");
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::size_t dot = base.find('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

bool resolveElement(std::string_view symbol, std::uint8_t& z) {
  symbol = trim(symbol);
  if (isDummySymbol(symbol)) {
    z = 0;
    return true;
  }
  z = elementFromSymbol(symbol);
  return z != 0;
}

void normalizeBonds(std::vector<Bond>& bonds) {
  for (Bond& bond : bonds) {
    if (bond.a > bond.b) std::swap(bond.a, bond.b);
  }
  std::sort(bonds.begin(), bonds.end(), [](const Bond& l, const Bond& r) {
    return l.a != r.a ? l.a < r.a : (l.b != r.b ? l.b < r.b : l.order > r.order);
  });
  bonds.erase(std::unique(bonds.begin(), bonds.end(),
                          [](const Bond& l, const Bond& r) { return l.a == r.a && l.b == r.b; }),
              bonds.end());
}

bool perceiveForFile(const std::vector<Atom>& atoms, const std::string& file,
                     std::vector<Bond>& bonds, std::vector<std::string>& warnings,
                     std::string& error) {
  PerceivedBonds perceived = perceiveBonds(atoms);
  if (!perceived.error.empty()) {
    error = file + ": bonds cannot be perceived: " + perceived.error;
    return false;
  }
  if (perceived.closePairs > 0) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "%zu atom pairs are closer than %.1f A (duplicate atoms?); they get no bond",
                  perceived.closePairs, static_cast<double>(kMinBondDistance));
    warnings.push_back(file + ": " + text);
  }
  if (perceived.cappedAtoms > 0) {
    warnings.push_back(file + ": " + std::to_string(perceived.cappedAtoms) +
                       " atoms are within bonding distance of more than " +
                       std::to_string(kMaxBondsPerAtom) + " atoms; each keeps its nearest " +
                       std::to_string(kMaxBondsPerAtom));
  }
  bonds = std::move(perceived.bonds);
  return true;
}

}  // namespace detail

namespace {

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lowerCopy(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;  // 1 GiB

}  // namespace

std::optional<Format> formatFromPath(std::string_view path) {
  std::string p = lowerCopy(path);
  // gemmi-read formats may be gzip-compressed; the others must be decompressed first.
  const bool gz = endsWith(p, ".gz");
  if (gz) p.resize(p.size() - 3);
  if (endsWith(p, ".pdb") || endsWith(p, ".ent")) return Format::Pdb;
  if (endsWith(p, ".cif") || endsWith(p, ".mmcif")) return Format::Mmcif;
  if (gz) return std::nullopt;
  if (endsWith(p, ".xyz")) return Format::Xyz;
  if (endsWith(p, ".mol") || endsWith(p, ".sdf") || endsWith(p, ".sd") || endsWith(p, ".mdl")) {
    return Format::Mol;
  }
  if (endsWith(p, ".cml")) return Format::Cml;
  if (endsWith(p, ".jcfmol")) return Format::Compact;
  return std::nullopt;
}

ReadResult readMolecule(const std::string& path, const ReadOptions& options) {
  ReadResult result;
  const std::optional<Format> format = formatFromPath(path);
  if (!format) {
    const std::string p = lowerCopy(path);
    if (endsWith(p, ".gz") || endsWith(p, ".z") || endsWith(p, ".bz2") || endsWith(p, ".xz")) {
      result.error = path +
                     ": compressed file (only .pdb.gz, .ent.gz, .cif.gz and .mmcif.gz are read "
                     "as they are; gzip: decompress first, e.g. `gunzip -k " +
                     path + "`, then read the .xyz/.sdf/.cml it gives)";
    } else {
      result.error = path +
                     ": unknown molecule file extension; use .xyz, .mol, .sdf, .pdb, .ent, .cif, "
                     ".mmcif (also .gz) or .cml";
    }
    return result;
  }
  std::string text;
  if (std::string e = fileio::readFileLimited(path, kMaxFileBytes, text); !e.empty()) {
    result.error = path + ": " + e;
    return result;
  }
  return readMoleculeText(text, *format, path, options);
}

ReadResult readMoleculeText(std::string_view text, Format format, const std::string& nameForErrors,
                            const ReadOptions& options) {
  if (text.size() > kMaxFileBytes) {
    return detail::fail(nameForErrors, 1, "text is larger than 1 GiB; split it");
  }
  const bool structure = format == Format::Pdb || format == Format::Mmcif;
  std::string inflated;
  if (detail::isGzip(text)) {
    if (!structure)
      return detail::fail(nameForErrors, 1, "gzip-compressed data; gzip: decompress first");
    if (std::string e = detail::gunzip(text, kMaxFileBytes, inflated); !e.empty()) {
      ReadResult result;
      result.error = nameForErrors + ": " + e;
      return result;
    }
    text = inflated;
  }
  if (!structure && options.model != 1) {
    ReadResult result;
    result.error = nameForErrors + ": model " + std::to_string(options.model) +
                   " requested, but only PDB and mmCIF files have models; use model 1";
    return result;
  }
  ReadResult result;
  switch (format) {
    case Format::Xyz:
      result = detail::readXyz(text, nameForErrors);
      break;
    case Format::Mol:
      result = detail::readMol(text, nameForErrors);
      break;
    case Format::Pdb:
      result = detail::readPdb(text, nameForErrors, options);
      break;
    case Format::Mmcif:
      result = detail::readMmcif(text, nameForErrors, options);
      break;
    case Format::Cml:
      result = detail::readCml(text, nameForErrors);
      break;
    case Format::Compact:
      result = detail::readCompact(text, nameForErrors);
      break;
  }
  if (!result.molecule) return result;
  Molecule& m = *result.molecule;
  if (m.name.empty()) m.name = detail::stemOf(nameForErrors);
  // A compact molecule carries the bonds its writer read or perceived.
  if (m.bondsFromFile || format == Format::Compact) {
    result.error = denseCellError(m.atoms);
    if (result.error.empty())
      detail::normalizeBonds(m.bonds);
    else
      result.error = nameForErrors + ": " + result.error;
  } else {
    detail::perceiveForFile(m.atoms, nameForErrors, m.bonds, result.warnings, result.error);
  }
  if (!result.error.empty()) result.molecule.reset();
  return result;
}

}  // namespace jcf::molecule
