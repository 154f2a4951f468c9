#pragma once
// Mesa's Adreno compiler (ir3_compiler, a6xx) on one program: the fragment shader's
// instruction statistics as it prints them ("; FRAG prog 0/0: 48 instr, 7 nops, 41 non-nops,
// ..." and the per-category counts: cat2/cat3 ALU, cat4 special functions, cat5 texture).
#include <string>
#include <string_view>

namespace jcf::bench {

struct Ir3Fragment {
  unsigned instructions = 0, nops = 0, nonNops = 0, movs = 0;
  unsigned category[8] = {};  // cat0 .. cat7
  std::string error;          // non-empty when there are no figures
  bool ok() const { return error.empty(); }
};

Ir3Fragment parseIr3Output(std::string_view text);
Ir3Fragment compileWithIr3(const std::string& tool, std::string_view vertexEssl,
                           std::string_view fragmentEssl);

}  // namespace jcf::bench
