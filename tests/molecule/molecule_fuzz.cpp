// libFuzzer target: every input is read as XYZ, MOL, PDB, mmCIF, CML and the compact form (PDB and
// mmCIF also through gzip when it starts with the gzip magic); a successful read must give a
// consistent molecule (bond indices in range, a < b, sorted) and a finite bounding sphere.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "jcf/molecule/molecule.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using jcf::molecule::Format;
  for (Format format :
       {Format::Xyz, Format::Mol, Format::Pdb, Format::Mmcif, Format::Cml, Format::Compact}) {
    const jcf::molecule::ReadResult r = jcf::molecule::readMoleculeText(text, format, "fuzz");
    if (!r.molecule) {
      if (r.error.empty()) std::abort();
      continue;
    }
    const jcf::molecule::Molecule& m = *r.molecule;
    if (m.atoms.empty()) std::abort();
    for (std::size_t i = 0; i < m.bonds.size(); ++i) {
      const jcf::molecule::Bond& b = m.bonds[i];
      if (b.a >= b.b || b.b >= m.atoms.size()) std::abort();
      if (i > 0 &&
          (m.bonds[i - 1].a > b.a || (m.bonds[i - 1].a == b.a && m.bonds[i - 1].b >= b.b))) {
        std::abort();
      }
    }
    const jcf::molecule::Bounds bounds = jcf::molecule::boundingSphere(m);
    if (!std::isfinite(bounds.radius) || bounds.radius <= 0.0f) std::abort();
  }
  return 0;
}
