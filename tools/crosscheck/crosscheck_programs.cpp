#include "crosscheck_programs.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "backend/source_digest.h"
#include "jcf/fileio/read_file.h"
#include "jcf/validate.h"
#include "pipeline/compile_config.h"

namespace jcf::crosscheck {

namespace {

using nlohmann::json;

// The cross-check's inputs are committed files: one that cannot be read is a broken checkout.
std::string readText(const std::string& path) {
  std::string text;
  if (std::string e = fileio::readFileLimited(path, 64u << 20, text); !e.empty())
    throw std::runtime_error(path + ": " + e);
  return text;
}

budget::StageCycles figuresOf(const json& j) {
  return budget::StageCycles{j.at("fma").get<double>(),     j.at("cvt").get<double>(),
                             j.at("sfu").get<double>(),     j.at("varying").get<double>(),
                             j.at("texture").get<double>(), j.at("loadStore").get<double>()};
}

budget::StageCycles sum(const budget::StageCycles& a, const budget::StageCycles& b) {
  return budget::StageCycles{a.fma + b.fma,         a.cvt + b.cvt,
                             a.sfu + b.sfu,         a.varying + b.varying,
                             a.texture + b.texture, a.loadStore + b.loadStore};
}

}  // namespace

// The paper configs as written, and at 4x MSAA as the shipped profiles compile them (their
// surface programs then carry the edge-coverage code).
std::vector<NamedConfig> paperConfigs(const std::string& sourceDir) {
  std::vector<NamedConfig> configs;
  for (const char* name : {"advertisement", "education", "future", "scientific"}) {
    const std::string text = readText(sourceDir + "/configs/" + name + ".json");
    configs.push_back({std::string(name) + ".json", text});
    std::string multisampled = text;
    const std::string camera = "\"camera\": {";
    multisampled.insert(multisampled.find(camera) + camera.size(), " \"msaa\": 4,");
    configs.push_back({std::string(name) + "-msaa4.json", multisampled});
  }
  return configs;
}

std::vector<NamedConfig> committedRandomConfigs(const std::string& sourceDir) {
  std::vector<NamedConfig> configs;
  const json random =
      json::parse(readText(sourceDir + "/tests/budget/data/crosscheck_configs.json"));
  for (const json& c : random.at("configs"))
    configs.push_back({c.at("name").get<std::string>(), c.at("config").dump()});
  return configs;
}

std::vector<NamedConfig> configsInDirectory(const std::string& dir) {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<NamedConfig> configs;
  for (const auto& p : paths)
    configs.push_back({std::filesystem::path(p).filename().string(), readText(p)});
  return configs;
}

std::vector<Program> distinctPrograms(const std::vector<NamedConfig>& configs,
                                      std::vector<std::string>& errors, int jobs) {
  std::vector<Program> programs;
  std::set<std::string> seen;
  variants::ProgramBuilder builder;
  for (const NamedConfig& c : configs) {
    LoadResult loaded = loadConfigText(c.text, c.name);
    if (!loaded.config) {
      errors.push_back(c.name + ": not a valid JCF");
      continue;
    }
    const auto out = pipeline::compileConfig(*loaded.config, c.text, c.name, builder, jobs);
    if (!out.ok()) {
      errors.push_back(c.name + ": " + spirv::formatDiagnostics(out.diagnostics));
      continue;
    }
    for (const auto& p : out.programs) {
      const auto bp = std::find_if(out.bundle.programs.begin(), out.bundle.programs.end(),
                                   [&](const auto& b) { return b.name == p.name; });
      if (bp == out.bundle.programs.end()) continue;
      std::string digest = backend::sourceDigest(bp->vertexSource, bp->fragmentSource);
      if (!seen.insert(digest).second) continue;
      programs.push_back({c.name, p.name, std::move(digest), bp->vertexSource, bp->fragmentSource,
                          budget::analyzeProgram(p.name, p.vertexSpirv, p.fragmentSpirv)});
    }
  }
  return programs;
}

budget::StageCycles modelFragment(const Program& p, const budget::Throughput& t) {
  return budget::modelCycles(p.cost.fragment.total, t);
}

budget::StageCycles modelVertex(const Program& p, const budget::Throughput& t) {
  return budget::modelCycles(p.cost.vertex.total, t);
}

budget::StageCycles MesaStages::vertex() const { return sum(position, varying); }

std::map<std::string, MesaRow> readMesaTable(const std::string& path) {
  const json table = json::parse(readText(path));
  std::map<std::string, MesaRow> byDigest;
  for (const json& p : table.at("programs")) {
    MesaRow m;
    m.label = p.at("config").get<std::string>() + " " + p.at("program").get<std::string>();
    auto stages = [](const json& j) {
      return MesaStages{figuresOf(j.at("fragment")), figuresOf(j.at("position")),
                        figuresOf(j.at("varying"))};
    };
    m.valhall = stages(p);
    if (p.contains("G52")) m.bifrost = stages(p.at("G52"));
    byDigest[p.at("digest").get<std::string>()] = m;
  }
  return byDigest;
}

}  // namespace jcf::crosscheck
