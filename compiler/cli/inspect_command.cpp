#include "cli/inspect_command.h"

#include <algorithm>
#include <ostream>

#include "cli/bundle_json.h"
#include "jcf/bundle/codec.h"

namespace jcf::cli {
namespace {

std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

int runInspect(const InspectOptions& options, std::ostream& out, std::ostream& err) {
  bundle::ReadResult read = bundle::readBundleFile(options.bundle);
  if (!read.bundle) {
    err << options.bundle << ": error: " << read.error << "\n";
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
    for (const auto& p : b.programs) err << " " << p.name;
    err << "\n";
    return 1;
  }
  nlohmann::ordered_json j = toJson(b);
  if (options.json) {
    out << j.dump(2) << "\n";
    return 0;
  }
  out << options.bundle << ": " << b.compilerVersion << ", from " << b.sourceName << " (sha256 "
      << j["source"]["sha256"].get<std::string>().substr(0, 16) << "...)\n";
  out << "camera: " << (b.camera.orthographic ? "orthographic" : "perspective") << "\n";
  out << "targets:\n";
  if (b.targets.empty()) out << "  (none: every pass draws into the output)\n";
  for (const auto& t : j["targets"])
    out << "  " << t["name"].get<std::string>() << " " << t["format"].get<std::string>() << "\n";
  out << "passes:\n";
  for (const auto& p : j["passes"]) {
    out << "  " << p["name"].get<std::string>() << " [" << p["kind"].get<std::string>() << "] "
        << p["program"].get<std::string>() << " -> " << p["colorTargets"].dump();
    if (!p["depthTarget"].get<std::string>().empty())
      out << " depth " << p["depthTarget"].get<std::string>();
    if (!p["inputs"].empty()) out << " reads " << p["inputs"].dump();
    out << "\n";
  }
  out << "programs:\n";
  for (const auto& p : b.programs)
    out << "  " << p.name << ": " << p.variantKey << " (" << lineCount(p.vertexSource) << " + "
        << lineCount(p.fragmentSource) << " lines, " << p.uniforms.size() << " uniforms, "
        << p.samplers.size() << " samplers)\n";
  out << "lights the runtime feeds: " << b.lights.size() << "\n";
  return 0;
}

}  // namespace jcf::cli
