// The budget model against Mesa's Mali compilers (bench/mesa_crosscheck.sh): every distinct
// program of the paper configs and the committed random configs, and of a fresh random set the
// model was never tuned on, through the model and through bifrost_compiler for Mali-G57 and
// G78 (Valhall) and G52 (Bifrost). Writes bench/results/mesa_crosscheck.{json,md}, the points
// of the plots, and with --write-table the table the calibration test pins the model to.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "backend/mesa_backend.h"
#include "backend/tool_location.h"
#include "crosscheck_programs.h"
#include "ir3_statistics.h"
#include "jcf/budget/profile.h"
#include "model_agreement.h"

namespace {

using jcf::backend::MesaBackend;
using jcf::backend::MesaProgramResult;
using jcf::backend::ShaderDbFormat;
using jcf::backend::ShaderDbStage;
using jcf::budget::Agreement;
using jcf::budget::ProgramPair;
using jcf::budget::StageCycles;
using jcf::crosscheck::Program;
using nlohmann::ordered_json;

struct Options {
  bool paperOnly = false;  // the four paper configs only (the test of the bench itself)
  std::string tool, ir3, fresh, results = std::string(JCF_SOURCE_DIR) + "/bench/results", table;
};

StageCycles cyclesOf(const ShaderDbStage& s) {
  if (s.format == ShaderDbFormat::Bifrost)  // Bifrost has one arithmetic pipe
    return StageCycles{
        .fma = s.arith, .varying = s.varying, .texture = s.texture, .loadStore = s.loadStore};
  return StageCycles{s.fma, s.cvt, s.sfu, s.varying, s.texture, s.loadStore};
}

StageCycles vertexOf(const MesaProgramResult& r) {
  StageCycles v;
  for (const ShaderDbStage* s : r.vertex()) {
    const StageCycles c = cyclesOf(*s);
    v = StageCycles{v.fma + c.fma,         v.cvt + c.cvt,         v.sfu + c.sfu,
                    v.varying + c.varying, v.texture + c.texture, v.loadStore + c.loadStore};
  }
  return v;
}

// Runs |work(i)| for every i < n on all hardware threads.
template <typename Work>
void parallelFor(std::size_t n, Work work) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t)
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) work(i);
    });
  for (auto& w : workers) w.join();
}

// Every program through |backend|, results in program order.
std::vector<MesaProgramResult> compileAll(MesaBackend& backend, const std::vector<Program>& ps) {
  std::vector<MesaProgramResult> results(ps.size());
  parallelFor(ps.size(), [&](std::size_t i) {
    results[i] = backend.compile(ps[i].vertexEssl, ps[i].fragmentEssl);
  });
  return results;
}

ordered_json agreementJson(const Agreement& g) {
  ordered_json j{{"programs", g.programs},
                 {"spearman", g.spearman},
                 {"boundMeanAbsolutePercent", g.boundMeanAbsolutePercent},
                 {"boundPipeAgreementPercent", g.boundPipeAgreement},
                 {"meanModelOverMesa", g.meanRatio}};
  ordered_json pipes = ordered_json::object();
  for (std::size_t i = 0; i < jcf::budget::kPipeNames.size(); ++i)
    pipes[jcf::budget::kPipeNames[i]] = {{"meanAbsolutePercent", g.pipes[i].meanAbsolutePercent},
                                         {"programsInPercent", g.pipes[i].counted},
                                         {"meanAbsoluteCycles", g.pipes[i].meanAbsoluteCycles}};
  j["pipes"] = pipes;
  return j;
}

ordered_json figuresJson(const ShaderDbStage& s) {
  const StageCycles c = cyclesOf(s);  // Bifrost's arithmetic pipe as "fma"
  return {{"cycles", s.cycles},
          {"fma", c.fma},
          {"cvt", s.cvt},
          {"sfu", s.sfu},
          {"varying", s.varying},
          {"texture", s.texture},
          {"loadStore", s.loadStore},
          {"instructions", s.instructions},
          {"threads", s.threads}};
}

struct AdrenoResult {
  std::string set;
  std::size_t programs = 0, failed = 0;
  double spearmanInstructions = 0;  // ir3's non-nop instructions against the model's ops
  double spearmanAlu = 0;           // cat2 + cat3 + cat4 against FMA + CVT + SFU ops
  double aluOverModel = 0;          // mean ratio of those
  std::string firstFailure;
};

struct SetResult {
  std::string set, gpu;
  Agreement fragment, vertex;
  std::size_t failed = 0;
  std::string firstFailure;
};

struct Run {
  std::vector<SetResult> sets;
  std::vector<AdrenoResult> adreno;
  std::ofstream points;
  ordered_json table = ordered_json::array();
  std::size_t g57DiffersFromG78 = 0;
};

// Adreno: ir3 reports instruction counts, not cycles per pipe, so its counts are ranked
// against the model's operation counts.
void crossCheckAdreno(const std::string& set, const std::vector<Program>& programs,
                      const Options& o, Run& run) {
  std::vector<jcf::bench::Ir3Fragment> results(programs.size());
  parallelFor(programs.size(), [&](std::size_t i) {
    results[i] =
        jcf::bench::compileWithIr3(o.ir3, programs[i].vertexEssl, programs[i].fragmentEssl);
  });
  AdrenoResult r{set, 0, 0, 0, 0, 0, {}};
  std::vector<double> modelOps, modelAlu, ir3Instructions, ir3Alu;
  double ratio = 0;
  for (std::size_t i = 0; i < programs.size(); ++i) {
    if (!results[i].ok()) {
      if (r.failed++ == 0)
        r.firstFailure = programs[i].config + " " + programs[i].name + ": " + results[i].error;
      continue;
    }
    const auto& t = programs[i].cost.fragment.total;
    const unsigned* c = results[i].category;
    modelAlu.push_back(t.fma + t.cvt + t.sfu);
    modelOps.push_back(t.fma + t.cvt + t.sfu + t.texture);
    ir3Instructions.push_back(results[i].nonNops);
    ir3Alu.push_back(c[2] + c[3] + c[4]);
    if (modelAlu.back() > 0) ratio += ir3Alu.back() / modelAlu.back();
  }
  r.programs = modelOps.size();
  r.spearmanInstructions = jcf::budget::spearman(modelOps, ir3Instructions);
  r.spearmanAlu = jcf::budget::spearman(modelAlu, ir3Alu);
  r.aluOverModel = r.programs ? ratio / static_cast<double>(r.programs) : 0;
  std::printf(
      "%-9s Adreno 630 (ir3): %zu programs, Spearman instructions %.3f, ALU %.3f, "
      "ir3 ALU / model ops %.2f; %zu failed\n",
      set.c_str(), r.programs, r.spearmanInstructions, r.spearmanAlu, r.aluOverModel, r.failed);
  run.adreno.push_back(r);
}

void crossCheck(const std::string& set, const std::vector<Program>& programs, const Options& o,
                Run& run) {
  if (!o.ir3.empty()) crossCheckAdreno(set, programs, o, run);
  std::map<std::string, std::vector<MesaProgramResult>> byGpu;
  for (const char* gpu : {"Mali-G57", "Mali-G78", "Mali-G52"}) {
    // Each GPU against the profile that stands for it (its "gpu" key); G78 at the defaults.
    jcf::budget::Throughput throughput;
    for (const char* name : {"low-end", "mid-range"}) {
      const auto profile = jcf::budget::loadProfile(std::string(JCF_SOURCE_DIR) +
                                                    "/configs/budgets/" + name + ".json");
      if (profile.ok() && profile.profile().gpu == gpu) throughput = profile.profile().throughput;
    }
    MesaBackend backend(o.tool, gpu);
    byGpu[gpu] = compileAll(backend, programs);
    std::vector<ProgramPair> fragment, vertex;
    SetResult r{set, gpu, {}, {}, 0, {}};
    for (std::size_t i = 0; i < programs.size(); ++i) {
      const MesaProgramResult& m = byGpu[gpu][i];
      if (!m.ok() || m.fragment() == nullptr) {
        if (r.failed++ == 0)
          r.firstFailure = programs[i].config + " " + programs[i].name + ": " + m.error;
        continue;
      }
      const std::string label = programs[i].config + " " + programs[i].name;
      const StageCycles mf = jcf::crosscheck::modelFragment(programs[i], throughput);
      const StageCycles mv = jcf::crosscheck::modelVertex(programs[i], throughput);
      fragment.push_back({label, mf, cyclesOf(*m.fragment())});
      vertex.push_back({label, mv, vertexOf(m)});
      run.points << set << '\t' << gpu << '\t' << label << '\t' << mf.bound() << '\t'
                 << fragment.back().backend.bound() << '\t' << mv.bound() << '\t'
                 << vertex.back().backend.bound() << '\n';
    }
    r.fragment = jcf::budget::compare(fragment);
    r.vertex = jcf::budget::compare(vertex);
    std::printf(
        "%-9s %-8s fragment: %zu programs, Spearman %.3f, bound %.1f%% error, bound pipe "
        "%.1f%%; vertex: Spearman %.3f, %.1f%% error, %.1f%%; %zu failed\n",
        set.c_str(), gpu, r.fragment.programs, r.fragment.spearman,
        r.fragment.boundMeanAbsolutePercent, r.fragment.boundPipeAgreement, r.vertex.spearman,
        r.vertex.boundMeanAbsolutePercent, r.vertex.boundPipeAgreement, r.failed);
    run.sets.push_back(r);
  }
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const auto& a = byGpu["Mali-G57"][i];
    const auto& b = byGpu["Mali-G78"][i];
    if (!a.ok() || !b.ok()) continue;
    bool same = a.stages.size() == b.stages.size();
    for (std::size_t k = 0; same && k < a.stages.size(); ++k)
      same = a.stages[k].cycles == b.stages[k].cycles && a.stages[k].fma == b.stages[k].fma &&
             a.stages[k].instructions == b.stages[k].instructions;
    if (!same) ++run.g57DiffersFromG78;
  }
  if (set != "committed") return;
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const MesaProgramResult& m = byGpu["Mali-G78"][i];
    const MesaProgramResult& b = byGpu["Mali-G52"][i];
    const auto v = m.vertex();
    const auto bv = b.vertex();
    if (!m.ok() || m.fragment() == nullptr || v.size() != 2) continue;
    ordered_json row{{"digest", programs[i].digest},   {"config", programs[i].config},
                     {"program", programs[i].name},    {"fragment", figuresJson(*m.fragment())},
                     {"position", figuresJson(*v[0])}, {"varying", figuresJson(*v[1])}};
    if (b.ok() && b.fragment() != nullptr && bv.size() == 2)
      row["G52"] = {{"fragment", figuresJson(*b.fragment())},
                    {"position", figuresJson(*bv[0])},
                    {"varying", figuresJson(*bv[1])}};
    run.table.push_back(row);
  }
}

// One program per line, so that a regenerated table diffs by program.
void writeTable(const std::string& path, const ordered_json& programs, const std::string& mesa) {
  std::ofstream out(path, std::ios::binary);
  out << "{\"tool\":\"bifrost_compiler\",\"mesa\":" << ordered_json(mesa).dump()
      << ",\"gpu\":\"Mali-G78, and G52 (Bifrost: fma is its arithmetic pipe)\",\"written "
         "by\":\"bench/mesa_crosscheck.sh\",\"programs\":[\n";
  for (std::size_t i = 0; i < programs.size(); ++i)
    out << programs[i].dump() << (i + 1 < programs.size() ? ",\n" : "\n");
  out << "]}\n";
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", v);
  return b;
}

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

void writeMarkdown(const std::string& path, const Run& run, const std::string& mesa) {
  std::ofstream md(path);
  md << "# The budget model against Mesa's Mali compilers\n\n"
     << "`bench/mesa_crosscheck.sh`: every distinct program through the model and through Mesa "
     << mesa << "'s `bifrost_compiler` (patched, `tools/mesa/patches`). *committed*: the paper "
     << "configs and the 200 random configs of `tests/budget/data/crosscheck_configs.json`, "
     << "whose Mali-G78 figures the calibration test pins; *fresh*: 200 random configs of "
     << "another seed, never used to tune the model. Static totals on both sides (every "
     << "instruction once). Goals: Spearman >= 0.95, bound-cycle error <= 20 %, bound pipe "
     << ">= 90 %. Mali-G52 is Bifrost: one arithmetic pipe, so the model's FMA/CVT/SFU are "
     << "compared as their sum (the profile's `sharedArithmetic`).\n\n"
     << "| set | GPU | stage | programs | Spearman | bound-cycle error | model/Mesa | bound pipe "
        "agrees | FMA | CVT | SFU | V | TEX | LS |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SetResult& r : run.sets)
    for (const auto& [stage, g] : {std::pair<const char*, const Agreement&>{"fragment", r.fragment},
                                   std::pair<const char*, const Agreement&>{"vertex", r.vertex}}) {
      md << "| " << r.set << " | " << r.gpu << " | " << stage << " | " << g.programs << " | "
         << fixed3(g.spearman) << " | " << percent(g.boundMeanAbsolutePercent) << " | "
         << fixed3(g.meanRatio) << " | " << percent(g.boundPipeAgreement);
      for (const auto& p : g.pipes)
        md << " | " << (p.counted ? percent(p.meanAbsolutePercent) : "-");
      md << " |\n";
    }
  md << "\nPer-pipe columns: mean error where Mesa's pipe is at least 1/16 cycle. Mali-G57 and "
     << "G78 differ on " << run.g57DiffersFromG78 << " programs.\n";
  if (!run.adreno.empty()) {
    md << "\nAdreno 630 (`ir3_compiler --gpu 630`, a6xx) prints instruction counts, not cycles "
       << "per pipe; they are ranked against the model's operation counts (fragment shaders):\n\n"
       << "| set | programs | Spearman, non-nop instructions vs model ops | Spearman, ALU "
          "(cat2-4) vs FMA+CVT+SFU ops | ir3 ALU / model ops |\n|---|---|---|---|---|\n";
    for (const AdrenoResult& r : run.adreno)
      md << "| " << r.set << " | " << r.programs << " | " << fixed3(r.spearmanInstructions) << " | "
         << fixed3(r.spearmanAlu) << " | " << fixed3(r.aluOverModel) << " |\n";
    for (const AdrenoResult& r : run.adreno)
      if (r.failed)
        md << "\n"
           << r.set << " on Adreno: " << r.failed << " programs failed, first " << r.firstFailure
           << "\n";
  }
  for (const SetResult& r : run.sets)
    if (r.failed)
      md << "\n"
         << r.set << " on " << r.gpu << ": " << r.failed << " programs failed, first "
         << r.firstFailure << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--paper-only") {
      o.paperOnly = true;
      continue;
    }
    std::string* value = a == "--tool"          ? &o.tool
                         : a == "--ir3"         ? &o.ir3
                         : a == "--fresh"       ? &o.fresh
                         : a == "--results"     ? &o.results
                         : a == "--write-table" ? &o.table
                                                : nullptr;
    if (value == nullptr || i + 1 >= argc) {
      std::fprintf(stderr, "mesa_crosscheck: unknown option or missing value: %s\n", a.c_str());
      return 2;
    }
    *value = argv[++i];
  }
  if (o.tool.empty()) {
    std::fprintf(
        stderr,
        "usage: mesa_crosscheck --tool BIFROST_COMPILER [--ir3 IR3_COMPILER] [--fresh DIR] "
        "[--results DIR] [--write-table FILE] [--paper-only]\n");
    return 2;
  }
  const std::string source = JCF_SOURCE_DIR;
  const std::string mesa = jcf::backend::mesaVersionOf(o.tool);
  Run run;
  run.points.open(o.results + "/mesa_crosscheck_points.tsv");
  run.points << "# set\tgpu\tprogram\tmodel_fragment\tmesa_fragment\tmodel_vertex\tmesa_vertex\n";
  std::vector<std::string> errors;
  auto committed = jcf::crosscheck::paperConfigs(source);
  if (!o.paperOnly)
    for (auto& c : jcf::crosscheck::committedRandomConfigs(source))
      committed.push_back(std::move(c));
  crossCheck("committed", jcf::crosscheck::distinctPrograms(committed, errors), o, run);
  if (!o.fresh.empty())
    crossCheck(
        "fresh",
        jcf::crosscheck::distinctPrograms(jcf::crosscheck::configsInDirectory(o.fresh), errors), o,
        run);
  for (const auto& e : errors) std::fprintf(stderr, "mesa_crosscheck: %s\n", e.c_str());
  ordered_json out{{"tool", o.tool}, {"mesa", mesa}, {"g57DiffersFromG78", run.g57DiffersFromG78}};
  ordered_json sets = ordered_json::array();
  for (const SetResult& r : run.sets)
    sets.push_back({{"set", r.set},
                    {"gpu", r.gpu},
                    {"failed", r.failed},
                    {"fragment", agreementJson(r.fragment)},
                    {"vertex", agreementJson(r.vertex)}});
  out["sets"] = sets;
  ordered_json adreno = ordered_json::array();
  for (const AdrenoResult& r : run.adreno)
    adreno.push_back({{"set", r.set},
                      {"gpu", "Adreno 630 (ir3_compiler --gpu 630)"},
                      {"programs", r.programs},
                      {"failed", r.failed},
                      {"spearmanInstructionsAgainstModelOps", r.spearmanInstructions},
                      {"spearmanAluAgainstModelArithmetic", r.spearmanAlu},
                      {"meanIr3AluOverModelOps", r.aluOverModel}});
  out["adreno"] = adreno;
  std::ofstream(o.results + "/mesa_crosscheck.json") << out.dump(2) << "\n";
  writeMarkdown(o.results + "/mesa_crosscheck.md", run, mesa);
  if (!o.table.empty()) writeTable(o.table, run.table, mesa);
  return errors.empty() ? 0 : 1;
}
