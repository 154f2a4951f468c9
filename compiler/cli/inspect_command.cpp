#include "cli/inspect_command.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>

#include "cli/bundle_json.h"
#include "jcf/bundle/codec.h"
#include "jcf/bundle/fields.h"
#include "jcf/diagnostic.h"

namespace jcf::cli {
namespace {

std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

std::string hexPrefix(const std::array<std::uint8_t, 32>& hash) {
  std::string out;
  char buffer[3];
  for (std::size_t i = 0; i < 8; ++i) {
    std::snprintf(buffer, sizeof buffer, "%02x", hash[i]);
    out += buffer;
  }
  return out;
}

}  // namespace

int runInspect(const InspectOptions& options, std::ostream& out, std::ostream& err) {
  bundle::ReadResult read = bundle::readBundleFile(options.bundle);
  if (!read.bundle) {
    err << printable(options.bundle) << ": error: " << printable(read.error) << "\n";
    return 1;
  }
  const bundle::Bundle& b = *read.bundle;
  if (!options.sourceOf.empty()) {
    for (const auto& p : b.programs)
      if (p.name == options.sourceOf) {
        out << "// " << p.name << ": vertex shader\n"
            << p.vertexSource << "\n// " << p.name << ": fragment shader\n"
            << p.fragmentSource;
        return 0;
      }
    err << options.bundle << ": error: no program named '" << options.sourceOf << "'; it has:";
    for (const auto& p : b.programs) err << " " << printable(p.name);
    err << "\n";
    return 1;
  }
  if (options.json) {
    // Bundle strings are bytes: invalid UTF-8 becomes U+FFFD instead of an exception.
    out << toJson(b).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  out << printable(options.bundle) << ": " << printable(b.compilerVersion) << ", from "
      << printable(b.sourceName) << " (sha256 " << hexPrefix(b.sourceHash) << "...)\n";
  out << "camera: " << (b.camera.orthographic ? "orthographic" : "perspective");
  // What the runtime adds to the atoms' bounds when it frames and clips (docs/runtime.md).
  if (b.camera.hullReach > 0)
    out << ", framed with hulls reaching " << b.camera.hullReach << " x object radius outside";
  out << "\n";
  out << "targets:\n";
  for (const auto& t : b.targets) {
    out << "  " << printable(t.name) << " " << bundle::spelling(t.format) << " "
        << bundle::spelling(t.role);
    if (t.fixedSize != 0) {
      out << " " << t.fixedSize << "x" << t.fixedSize;
    } else if (t.sizeDivisor != 1) {
      out << " 1/" << t.sizeDivisor;
    }
    if (t.samples > 1) out << " " << t.samples << "x multisampled";
    out << "\n";
  }
  out << "passes:\n";
  for (const auto& p : b.passes) {
    if (p.kind == bundle::PassKind::Resolve) {
      out << "  " << printable(p.name) << " [resolve]";
      for (const auto& r : p.resolves)
        out << " " << printable(b.targets[r.source].name) << " -> "
            << printable(b.targets[r.destination].name);
      out << "\n";
      continue;
    }
    const bundle::Program& program = b.programs[p.program];  // validated on reading
    out << "  " << printable(p.name) << " [" << bundle::spelling(p.kind) << " "
        << bundle::spelling(p.object) << "] " << printable(program.name) << " ->";
    for (const auto& c : p.colorTargets) {
      out << " " << printable(b.targets[c.target].name);
      if (c.clear != bundle::ColorClear::Keep)
        out << " (clear " << bundle::spelling(c.clear) << ")";
    }
    if (p.depthTarget != bundle::kNoIndex)
      out << " depth " << printable(b.targets[p.depthTarget].name);
    if (!p.inputs.empty()) {
      out << " reads";
      for (const auto& in : p.inputs) {
        out << " " << printable(program.samplers[in.sampler].name) << "="
            << printable(b.targets[in.target].name);
      }
    }
    if (p.lightSlot >= 0) out << " from light " << p.lightSlot;
    if (p.alphaToCoverage) out << " alpha-to-coverage";
    out << "\n";
  }
  out << "render passes:\n";
  for (std::size_t i = 0; i < b.renderPasses.size(); ++i) {
    const bundle::RenderPass& r = b.renderPasses[i];  // validated on reading
    out << "  " << i << ": " << printable(b.passes[r.firstPass].name);
    if (r.passCount > 1)
      out << " .. " << printable(b.passes[r.firstPass + r.passCount - 1].name) << " ("
          << r.passCount << " passes)";
    if (!r.invalidate.empty()) {
      out << ", then invalidates";
      for (std::uint32_t t : r.invalidate) out << " " << printable(b.targets[t].name);
    }
    out << "\n";
  }
  out << "programs:\n";
  for (const auto& p : b.programs)
    out << "  " << printable(p.name) << ": " << printable(p.variantKey) << " ("
        << lineCount(p.vertexSource) << " + " << lineCount(p.fragmentSource) << " lines, "
        << p.uniforms.size() << " uniforms, " << p.samplers.size() << " samplers)\n";
  out << "lights the runtime feeds: " << b.lights.size() << "\n";
  return 0;
}

}  // namespace jcf::cli
