#pragma once
// One program through Mesa's offline Mali compiler (bifrost_compiler, src/panfrost/bifrost in
// Mesa): its vertex and fragment ESSL written into a private temporary directory, compiled for
// one GPU with BIFROST_MESA_DEBUG=shaderdb, and the statistics it prints read back. Results are
// memoized by the sources' digest, so a program shared by several configs of one jcfc call is
// compiled once; concurrent callers of one program wait for the first.

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "backend/shader_db.h"
#include "variants/memo.h"  // header-only

namespace jcf::backend {

struct MesaProgramResult {
  std::vector<ShaderDbStage> stages;  // as printed: the vertex variant(s), then the fragment
  std::string error;                  // why there are no figures ("" when there are)
  bool ok() const { return error.empty(); }
  const ShaderDbStage* fragment() const;
  // MESA_SHADER_VERTEX, or the POSITION and VARYING variants of index-driven vertex shading.
  std::vector<const ShaderDbStage*> vertex() const;
};

class MesaBackend {
 public:
  // `gpu` as --gpu takes it ("Mali-G57", "G52"); `timeout` per program.
  MesaBackend(std::string toolPath, std::string gpu,
              std::chrono::milliseconds timeout = std::chrono::seconds(60));
  MesaProgramResult compile(std::string_view vertexEssl, std::string_view fragmentEssl);
  const std::string& toolPath() const { return tool_; }
  const std::string& gpu() const { return gpu_; }

 private:
  MesaProgramResult run(std::string_view vertexEssl, std::string_view fragmentEssl) const;
  std::string tool_, gpu_;
  std::chrono::milliseconds timeout_;
  variants::Memo<std::string, MesaProgramResult> memo_;
};

}  // namespace jcf::backend
