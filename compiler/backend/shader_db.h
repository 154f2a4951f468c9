#pragma once
// The statistics Mesa's Mali compiler prints with BIFROST_MESA_DEBUG=shaderdb, one line per
// compiled shader variant (src/panfrost/bifrost/bifrost_compile.c, va_print_stats and
// bi_print_stats), read into plain figures. Two formats:
//   Valhall: SHADER-DB: MESA_SHADER_FRAGMENT shader: 23 inst, 0.250000 cycles, 0.140625 fma,
//            0.109375 cvt, 0.250000 sfu, 0.250000 v, 0.000000 t, 0.000000 ls, 16 quadwords,
//            2 threads, 0 loops, 0:0 spills:fills
//   Bifrost: SHADER-DB: MESA_SHADER_FRAGMENT shader: 17 inst, 12 tuples, 2 clauses,
//            0.416667 cycles, 0.416667 arith, 0.000000 texture, 0.000000 vary, 0.000000 ldst,
//            14 quadwords, 2 threads[, 4 preloads], 0 loops, 0:0 spills:fills
// (preloads only on v7: G51, G76, G52, G31). Every cycle figure is Mesa's per-pipe count
// divided by its own peak rate, over every instruction once.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace jcf::backend {

enum class ShaderDbFormat { Valhall, Bifrost };

struct ShaderDbStage {
  ShaderDbFormat format = ShaderDbFormat::Valhall;
  // As printed: MESA_SHADER_VERTEX, MESA_SHADER_FRAGMENT, and for a vertex shader compiled for
  // index-driven vertex shading its two variants MESA_SHADER_POSITION, MESA_SHADER_VARYING.
  std::string stage;
  unsigned instructions = 0;
  unsigned tuples = 0, clauses = 0;  // Bifrost only
  double cycles = 0;                 // the bound: the largest of the pipes below
  // Per-pipe cycles. Valhall: fma, cvt, sfu, varying (v), texture (t), loadStore (ls).
  // Bifrost: arith, texture, varying (vary), loadStore (ldst).
  double fma = 0, cvt = 0, sfu = 0, arith = 0;
  double varying = 0, texture = 0, loadStore = 0;
  unsigned quadwords = 0, threads = 0, loops = 0, spills = 0, fills = 0;
  std::optional<unsigned> preloads;  // Bifrost v7 only

  // "vertex", "position", "varying", "fragment", "blend", ...: the stage without MESA_SHADER_.
  std::string shortStage() const;
  // The pipe with the most cycles, in the model's names (fma, cvt, sfu, arith, texture,
  // load/store, varying); "none" when every pipe is 0.
  std::string boundPipe() const;
};

struct ShaderDbLineResult {
  std::variant<ShaderDbStage, std::string> value;  // the figures or why the line is unreadable
  bool ok() const { return value.index() == 0; }
  const ShaderDbStage& stage() const { return std::get<0>(value); }
  const std::string& error() const { return std::get<1>(value); }
};

// One line, with or without its "SHADER-DB: " prefix and line end.
ShaderDbLineResult parseShaderDbLine(std::string_view line);

struct ShaderDbOutput {
  std::vector<ShaderDbStage> stages;  // in the order printed
  std::vector<std::string> errors;    // "line N: ..." for each SHADER-DB line not understood
};

// Every "SHADER-DB: " line of a tool's output; other lines are ignored.
ShaderDbOutput parseShaderDbOutput(std::string_view text);

}  // namespace jcf::backend
