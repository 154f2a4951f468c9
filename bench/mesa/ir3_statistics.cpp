#include "ir3_statistics.h"

#include <cstdio>
#include <fstream>

#include "backend/child_process.h"
#include "backend/temp_dir.h"

namespace jcf::bench {

Ir3Fragment parseIr3Output(std::string_view text) {
  Ir3Fragment f;
  bool counts = false, categories = false;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line(text.substr(at, end - at));
    at = end + 1;
    if (line.rfind("; FRAG prog", 0) != 0) continue;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const char* rest = line.c_str() + colon + 2;
    if (std::sscanf(rest, "%u instr, %u nops, %u non-nops, %u mov", &f.instructions, &f.nops,
                    &f.nonNops, &f.movs) == 4)
      counts = true;
    unsigned* c = f.category;
    if (std::sscanf(rest, "%u cat0, %u cat1, %u cat2, %u cat3, %u cat4, %u cat5, %u cat6, %u cat7",
                    &c[0], &c[1], &c[2], &c[3], &c[4], &c[5], &c[6], &c[7]) == 8)
      categories = true;
  }
  if (!counts || !categories) f.error = "no '; FRAG prog' statistics in ir3_compiler's output";
  return f;
}

Ir3Fragment compileWithIr3(const std::string& tool, std::string_view vertexEssl,
                           std::string_view fragmentEssl) {
  std::string error;
  auto dir = backend::TempDir::create("jcf-ir3", error);
  if (!dir) {
    Ir3Fragment f;
    f.error = error;
    return f;
  }
  std::ofstream(dir->path() + "/p.vert", std::ios::binary) << vertexEssl;
  std::ofstream(dir->path() + "/p.frag", std::ios::binary) << fragmentEssl;
  // --gpu 630: Adreno 630 (a6xx); the last file's stage is the one compiled.
  backend::ChildRequest request;
  request.argv = {tool, "--gpu", "630", dir->path() + "/p.vert", dir->path() + "/p.frag"};
  request.workingDirectory = dir->path();
  request.outputLimit = 16u << 20;  // it prints the NIR and the disassembly first
  const backend::ChildResult r = backend::runChild(request);
  if (!r.succeeded()) {
    Ir3Fragment f;
    f.error = "ir3_compiler: " + r.describe();
    return f;
  }
  return parseIr3Output(r.out + r.err);
}

}  // namespace jcf::bench
