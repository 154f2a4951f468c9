#pragma once
// The program set of the Mesa cross-check (docs/budget.md, "Held against Mesa's Mali
// compiler"): the paper configs, 200 committed random configs and any more from a directory,
// compiled, every distinct program (by its sources' digest) costed by the model; and the
// committed table of Mesa's figures for them. Shared by bench/mesa_crosscheck and the
// calibration test, so both judge the same programs the same way.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jcf/budget/cost.h"
#include "model_agreement.h"

namespace jcf::crosscheck {

struct NamedConfig {
  std::string name;  // file name, as the table records it
  std::string text;  // the JCF
};

std::vector<NamedConfig> paperConfigs(const std::string& sourceDir);
// tests/budget/data/crosscheck_configs.json.
std::vector<NamedConfig> committedRandomConfigs(const std::string& sourceDir);
// Every *.json of |dir|, sorted by name.
std::vector<NamedConfig> configsInDirectory(const std::string& dir);

struct Program {
  std::string config, name, digest;
  std::string vertexEssl, fragmentEssl;
  budget::ProgramCost cost;
};

// Compiles every config (on |jobs| threads each) and returns its programs, each distinct
// program once, in config order. A config that does not compile is an entry of |errors|.
std::vector<Program> distinctPrograms(const std::vector<NamedConfig>& configs,
                                      std::vector<std::string>& errors, int jobs = 2);

// The model's static totals as the backend reports them (by default at Mali-G78's peaks): the
// fragment shader, and the vertex shader (which Valhall runs as a position and a varying shader).
budget::StageCycles modelFragment(const Program& p, const budget::Throughput& t = {});
budget::StageCycles modelVertex(const Program& p, const budget::Throughput& t = {});

struct MesaStages {
  budget::StageCycles fragment, position, varying;
  budget::StageCycles vertex() const;  // position + varying
};

struct MesaRow {
  std::string label;                  // "config program"
  MesaStages valhall;                 // Mali-G78
  std::optional<MesaStages> bifrost;  // Mali-G52; fma holds its one arithmetic pipe
};

// tests/budget/data/mesa_valhall.json: digest -> Mesa's figures.
std::map<std::string, MesaRow> readMesaTable(const std::string& path);

}  // namespace jcf::crosscheck
