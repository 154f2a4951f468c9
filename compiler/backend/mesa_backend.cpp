#include "backend/mesa_backend.h"

#include <cstdint>

#include "backend/child_process.h"
#include "backend/source_digest.h"
#include "backend/temp_dir.h"
#include "jcf/fileio/atomic_write.h"

namespace jcf::backend {
namespace {

constexpr std::size_t kOutputLimit = 4 << 20;  // a failing compile's info log; stats are small
constexpr std::size_t kMessageLimit = 400;     // of the tool's own words in our message

std::string writeSource(const std::string& path, std::string_view text) {
  std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return fileio::writeFileAtomically(path, bytes, {}, fileio::Durability::Unflushed);
}

// The tool's own explanation in one line: its non-statistics output, stdout (the GLSL info
// log) first, lines joined by " / ", shortened.
std::string toolSays(const ChildResult& r) {
  std::string said;
  for (const std::string* stream : {&r.out, &r.err}) {
    std::size_t start = 0;
    while (start < stream->size()) {
      std::size_t end = std::min(stream->find('\n', start), stream->size());
      std::string line = stream->substr(start, end - start);
      start = end + 1;
      if (line.rfind("SHADER-DB: ", 0) == 0 || line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      said += (said.empty() ? "" : " / ") + line.substr(0, line.find_last_not_of(" \t\r") + 1);
    }
  }
  if (said.size() > kMessageLimit) said = said.substr(0, kMessageLimit) + "...";
  return said;
}

bool isVertexVariant(const ShaderDbStage& s) {
  return s.stage == "MESA_SHADER_VERTEX" || s.stage == "MESA_SHADER_POSITION" ||
         s.stage == "MESA_SHADER_VARYING";
}

}  // namespace

const ShaderDbStage* MesaProgramResult::fragment() const {
  for (const auto& s : stages)
    if (s.stage == "MESA_SHADER_FRAGMENT") return &s;
  return nullptr;
}

std::vector<const ShaderDbStage*> MesaProgramResult::vertex() const {
  std::vector<const ShaderDbStage*> out;
  for (const auto& s : stages)
    if (isVertexVariant(s)) out.push_back(&s);
  return out;
}

MesaBackend::MesaBackend(std::string toolPath, std::string gpu, std::chrono::milliseconds timeout)
    : tool_(std::move(toolPath)), gpu_(std::move(gpu)), timeout_(timeout) {}

MesaProgramResult MesaBackend::compile(std::string_view vertexEssl, std::string_view fragmentEssl) {
  return memo_.get(sourceDigest(vertexEssl, fragmentEssl),
                   [&] { return run(vertexEssl, fragmentEssl); });
}

MesaProgramResult MesaBackend::run(std::string_view vertexEssl,
                                   std::string_view fragmentEssl) const {
  MesaProgramResult result;
  std::string error;
  // The tool writes shader_N.bin into its working directory: give it one of its own.
  std::optional<TempDir> dir = TempDir::create("jcfc-mesa-", error);
  if (!dir) {
    result.error = error;
    return result;
  }
  // The extension tells the tool the stage.
  for (const auto& [name, text] :
       {std::pair{"program.vert", vertexEssl}, {"program.frag", fragmentEssl}})
    if (std::string e = writeSource(dir->path() + "/" + name, text); !e.empty()) {
      result.error = e;
      return result;
    }
  ChildRequest request;
  request.argv = {tool_, "--gpu=" + gpu_, "compile", "program.vert", "program.frag"};
  request.environment = {{"BIFROST_MESA_DEBUG", "shaderdb"}};
  request.workingDirectory = dir->path();
  request.outputLimit = kOutputLimit;
  request.timeout = timeout_;
  ChildResult child = runChild(request);
  const std::string said = toolSays(child);
  if (!child.succeeded()) {
    result.error =
        child.signal && !child.timedOut ? "crashed, " + child.describe() : child.describe();
    if (!said.empty()) result.error += ": " + said;
    return result;
  }
  ShaderDbOutput parsed = parseShaderDbOutput(child.err);
  if (!parsed.errors.empty()) {
    result.error = "cannot read its statistics: " + parsed.errors.front();
    return result;
  }
  result.stages = std::move(parsed.stages);
  if (result.stages.empty()) {
    result.error = "it printed no SHADER-DB statistics" + (said.empty() ? "" : ": " + said);
  } else if (!result.fragment() || result.vertex().empty()) {
    result.error = std::string("its statistics lack the ") +
                   (result.fragment() ? "vertex" : "fragment") + " stage";
    result.stages.clear();
  }
  return result;
}

}  // namespace jcf::backend
