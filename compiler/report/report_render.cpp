#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plan/frame_plan.h"
#include "report/budget_report.h"
#include "report/mesa_figures.h"

namespace jcf::report {
namespace {

using ojson = nlohmann::ordered_json;

std::string fixed(double v, int digits = 1) {
  if (std::isinf(v)) return "unbounded";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

struct Cells {
  std::string program, passes, fragment, pipes, path, vertex, uniforms, varyings, samplers, mediump,
      unspecialized, saving, arithmetic, verdict;
};

double pipeCycles(double count, double throughput) {
  return throughput > 0 ? count / throughput : 0;
}

Cells cellsOf(const ProgramRow& row, const budget::Throughput& t) {
  const budget::StageCost& fs = row.cost.fragment;
  const budget::StageCost& vs = row.cost.vertex;
  Cells c;
  c.program = row.program;
  c.passes = join(row.passes);
  double fragment = fs.longestPath ? budget::cycles(*fs.longestPath, t) : INFINITY;
  c.fragment = fixed(fragment);
  if (fs.longestPath) {
    const auto& p = *fs.longestPath;
    c.pipes = fixed(pipeCycles(p.fma, t.fma), 2) + "/" + fixed(pipeCycles(p.cvt, t.cvt), 2) + "/" +
              fixed(pipeCycles(p.sfu, t.sfu), 2) + "/" +
              fixed(pipeCycles(p.texture, t.texture), 2) + "/" +
              fixed(pipeCycles(p.loadStore, t.loadStore), 2) + "/" +
              fixed(pipeCycles(p.varying, t.varying), 2);
  } else {
    c.pipes = "unbounded";
  }
  c.path = fixed(budget::cycles(fs.shortestPath, t)) + "-" + c.fragment;
  c.vertex = vs.longestPath ? fixed(budget::cycles(*vs.longestPath, t)) : "unbounded";
  c.uniforms = std::to_string(vs.resources.uniformVectors) + "/" +
               std::to_string(fs.resources.uniformVectors);
  c.varyings = std::to_string(fs.resources.varyingVectors);
  c.samplers = std::to_string(fs.resources.samplers);
  c.mediump = fixed(100 * fs.mediumpShare(), 0) + "%";
  if (row.unspecializedFragmentCycles) {
    c.unspecialized = fixed(*row.unspecializedFragmentCycles);
    double base = *row.unspecializedFragmentCycles;
    c.saving =
        base > 0 && std::isfinite(fragment) ? fixed(100 * (base - fragment) / base, 0) + "%" : "-";
  } else {
    c.unspecialized = row.unspecializedUnbounded ? "unbounded" : "n/a";
    c.saving = "-";
  }
  c.arithmetic =
      fixed(row.arithmetic, 0) + " vs " +
      (row.unspecializedArithmetic ? fixed(*row.unspecializedArithmetic, 0)
                                   : std::string(row.unspecializedUnbounded ? "unbounded" : "n/a"));
  c.verdict = row.verdict.pass() ? "PASS" : "OVER";
  return c;
}

const char* kHeader[] = {"program",
                         "passes",
                         "frag cyc",
                         "FMA/CVT/SFU/TEX/LS/V",
                         "short-long",
                         "vert cyc",
                         "uniforms v/f",
                         "varyings",
                         "samplers",
                         "mediump",
                         "unspecialized",
                         "saving",
                         "ALU ops spec vs unspec",
                         "verdict"};

std::vector<std::string> asVector(const Cells& c) {
  return {c.program,  c.passes,   c.fragment, c.pipes,         c.path,   c.vertex,     c.uniforms,
          c.varyings, c.samplers, c.mediump,  c.unspecialized, c.saving, c.arithmetic, c.verdict};
}

// Mesa's columns, only when Mesa ran: fragment cycles, its bound pipe, vertex cycles (the
// position + varying variants of index-driven vertex shading, or the one vertex shader).
const char* kMesaHeader[] = {"Mesa frag cyc", "Mesa bound", "Mesa vert cyc"};

std::vector<std::string> mesaCells(const ProgramRow& row) {
  if (!row.mesa) return {"-", "-", "-"};
  if (!row.mesa->ok()) return {"failed", "-", "-"};
  const backend::ShaderDbStage* fs = row.mesa->fragment();
  std::string vertex;
  for (const auto* v : row.mesa->vertex())
    vertex += (vertex.empty() ? "" : "+") + fixed(v->cycles, 2);
  return {fixed(fs->cycles, 2), fs->boundPipe(), vertex};
}

std::vector<std::string> header(const BudgetReport& r) {
  std::vector<std::string> h(std::begin(kHeader), std::end(kHeader));
  if (r.backend.used()) h.insert(h.end(), std::begin(kMesaHeader), std::end(kMesaHeader));
  return h;
}

std::vector<std::string> cellsOfRow(const BudgetReport& r, const ProgramRow& row) {
  std::vector<std::string> cells = asVector(cellsOf(row, r.throughput));
  if (r.backend.used()) {
    std::vector<std::string> mesa = mesaCells(row);
    cells.insert(cells.end(), mesa.begin(), mesa.end());
  }
  return cells;
}

// Which real compiler's figures stand beside the model's, or why none do.
std::string backendLine(const BudgetReport& r) {
  const BackendSummary& b = r.backend;
  if (!b.used()) return "Mesa figures: none, model only: " + b.modelOnly;
  return "Mesa figures: " + b.tool + " (Mesa " +
         (b.version == "unknown" ? "version unknown" : b.version) + ") for " + b.gpu +
         "; Mesa counts every instruction once, the model's verdict uses the longest path";
}

std::string frameLine(const BudgetReport& r, const budget::Profile* = nullptr) {
  std::string out = "frame: " + fixed(r.frame.cyclesPerPixel) + " cycles/pixel, " +
                    fixed(r.frame.samplesPerPixel) + " texture samples/pixel over " +
                    std::to_string(r.frame.rows.size()) + " passes";
  for (const auto& line : r.frameVerdict.lines)
    out += "; " + line.limit + " " + fixed(line.value) + " of " + fixed(line.maximum, 0) +
           (line.pass() ? " PASS" : " OVER");
  return out;
}

double megabytes(double bytes) { return bytes / 1e6; }

// A path the project cannot test here, shown, never shipped (traffic.h).
std::string whatIfLine(const budget::FrameTraffic& t) {
  if (t.multisampledStores <= 0) return "";
  return "; what-if EXT_multisampled_render_to_texture (not in llvmpipe or WebGL 2): " +
         fixed(megabytes(t.bytesWithMultisampledRenderToTexture())) + " MB";
}

// Where the frame's DRAM traffic goes, and the frame rates of cycles and of bandwidth.
std::string trafficLine(const BudgetReport& r) {
  const budget::FrameTraffic& t = r.frame.traffic;
  const budget::Bytes& b = t.frame;
  const budget::FrameRate& fps = r.frame.fps;
  return "traffic: " + fixed(megabytes(t.bytesPerFrame())) + " MB per frame in " +
         std::to_string(t.renderPasses) + " render passes (loads " + fixed(megabytes(b.load)) +
         ", stores " + fixed(megabytes(b.store)) + ", resolves " +
         fixed(megabytes(b.resolveRead + b.resolveWrite)) + ", textures " +
         fixed(megabytes(b.textureRead)) + "); frame rate " + fixed(fps.alu, 0) +
         " fps by cycles, " + fixed(fps.bandwidth, 0) + " fps by bandwidth (" +
         fixed(r.device.bandwidthGBps) + " GB/s): estimate " + fixed(fps.estimate(), 0) + " fps" +
         whatIfLine(t);
}

// One line per pass: its cycles per pixel and its DRAM megabytes.
std::string passTable(const BudgetReport& r) {
  std::size_t width = 4;
  for (const auto& row : r.frame.rows) width = std::max(width, row.pass.size());
  std::string out = "  pass" + std::string(width - 4 + 2, ' ') + "cycles/px  MB\n";
  for (const auto& row : r.frame.rows) {
    std::string cycles = fixed(row.cyclesPerPixel, 2);
    out += "  " + row.pass + std::string(width - row.pass.size() + 2, ' ') + cycles +
           std::string(cycles.size() < 11 ? 11 - cycles.size() : 1, ' ') +
           fixed(megabytes(row.bytes.total())) + "\n";
  }
  return out;
}

}  // namespace

std::string renderText(const BudgetReport& r) {
  std::vector<std::vector<std::string>> rows{header(r)};
  std::vector<std::size_t> widths(rows[0].size());
  for (const auto& p : r.programs) rows.push_back(cellsOfRow(r, p));
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  std::string out = "budget of " + r.config + " against profile " + r.profile +
                    " (cycles per fragment, longest path):\n";
  for (const auto& row : rows) {
    out += "  ";
    for (std::size_t i = 0; i < row.size(); ++i) {
      out += row[i];
      if (i + 1 < row.size()) out += std::string(widths[i] - row[i].size() + 2, ' ');
    }
    out += "\n";
  }
  out += "  " + backendLine(r) + "\n";
  for (const auto& f : backendFailures(r)) out += "  Mesa failed on " + f + "\n";
  out += "  " + frameLine(r) + "\n";
  out += "  " + trafficLine(r) + "\n";
  out += passTable(r);
  for (const auto& m : r.overMessages) out += "  OVER " + m + "\n";
  out += std::string("  ") + (r.pass() ? "PASS" : "OVER BUDGET") + "\n";
  return out;
}

std::string renderMarkdown(const BudgetReport& r) {
  std::string out = "# Budget: " + r.config + " on profile `" + r.profile + "`\n\n";
  out +=
      "Cycles per fragment on the longest path (the profile's per-pipe weights, `docs/budget.md`); "
      "*unspecialized* is the same uber-shader with every specialization constant as a "
      "uniform.\n\n|";
  const std::vector<std::string> columns = header(r);
  for (const auto& h : columns) out += " " + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& p : r.programs) {
    out += "|";
    for (const auto& cell : cellsOfRow(r, p)) out += " " + cell + " |";
    out += "\n";
  }
  out += "\n" + backendLine(r) + "\n";
  const std::vector<std::string> failures = backendFailures(r);
  if (!failures.empty()) out += "\n";
  for (const auto& f : failures) out += "- Mesa failed on " + f + "\n";
  out += "\n**" + frameLine(r) + "**\n\n**" + trafficLine(r) + "**\n\n";
  out +=
      "| pass | program | fragments/pixel | cycles/pixel | samples/pixel | MB |"
      "\n|---|---|---|---|---|---|\n";
  for (const auto& row : r.frame.rows)
    out += "| " + row.pass + " | " + row.program + " | " + fixed(row.scale, 3) + " | " +
           fixed(row.cyclesPerPixel, 2) + " | " + fixed(row.samplesPerPixel, 2) + " | " +
           fixed(megabytes(row.bytes.total())) + " |\n";
  out += "\n";
  for (const auto& m : r.overMessages) out += "- **OVER** " + m + "\n";
  out += std::string("\nVerdict: **") + (r.pass() ? "PASS" : "OVER BUDGET") + "**\n";
  return out;
}

namespace {

// Per-pipe cycles (count / throughput) of one path, with the bound the model takes from them.
ojson pipesJson(const budget::PipeCounts& c, const budget::Throughput& t) {
  return {{"fma", pipeCycles(c.fma, t.fma)},
          {"cvt", pipeCycles(c.cvt, t.cvt)},
          {"sfu", pipeCycles(c.sfu, t.sfu)},
          {"texture", pipeCycles(c.texture, t.texture)},
          {"loadStore", pipeCycles(c.loadStore, t.loadStore)},
          {"varying", pipeCycles(c.varying, t.varying)},
          {"cycles", budget::cycles(c, t)},
          {"bound", budget::boundPipe(c, t)}};
}

ojson modelStageJson(const budget::StageCost& s, const budget::Throughput& t) {
  return {{"total", pipesJson(s.total, t)},
          {"longestPath", s.longestPath ? pipesJson(*s.longestPath, t) : ojson(nullptr)}};
}

ojson mesaStageJson(const backend::ShaderDbStage& s) {
  const bool valhall = s.format == backend::ShaderDbFormat::Valhall;
  ojson j = {{"stage", s.stage},
             {"format", valhall ? "valhall" : "bifrost"},
             {"instructions", s.instructions}};
  if (!valhall) {
    j["tuples"] = s.tuples;
    j["clauses"] = s.clauses;
  }
  j["cycles"] = s.cycles;
  j["bound"] = s.boundPipe();
  if (valhall) {
    j["fma"] = s.fma;
    j["cvt"] = s.cvt;
    j["sfu"] = s.sfu;
  } else {
    j["arith"] = s.arith;
  }
  j["texture"] = s.texture;
  j["loadStore"] = s.loadStore;
  j["varying"] = s.varying;
  j["quadwords"] = s.quadwords;
  j["threads"] = s.threads;
  if (s.preloads) j["preloads"] = *s.preloads;
  j["loops"] = s.loops;
  j["spills"] = s.spills;
  j["fills"] = s.fills;
  return j;
}

ojson mesaJson(const backend::MesaProgramResult& m) {
  if (!m.ok()) return {{"error", m.error}};
  ojson j = ojson::object();
  for (const auto& s : m.stages) j[s.shortStage()] = mesaStageJson(s);
  return j;
}

ojson finiteOrNull(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

// A pass's (or the frame's) DRAM bytes by kind.
ojson bytesJson(const budget::Bytes& b) {
  return {{"load", b.load},
          {"store", b.store},
          {"resolveRead", b.resolveRead},
          {"resolveWrite", b.resolveWrite},
          {"textureRead", b.textureRead},
          {"total", b.total()}};
}

ojson backendJson(const BackendSummary& b) {
  if (!b.used()) return {{"used", false}, {"modelOnly", b.modelOnly}};
  return {{"used", true},
          {"name", b.backend},
          {"tool", b.tool},
          {"mesaVersion", b.version},
          {"gpu", b.gpu}};
}

}  // namespace

ojson renderJson(const BudgetReport& r) {
  ojson programs = ojson::array();
  for (const auto& p : r.programs) {
    Cells c = cellsOf(p, r.throughput);
    ojson lines = ojson::array();
    for (const auto& l : p.verdict.lines)
      lines.push_back({{"limit", l.limit},
                       {"value", std::isinf(l.value) ? ojson(nullptr) : ojson(l.value)},
                       {"maximum", l.maximum},
                       {"pass", l.pass()}});
    auto cycles = [&r](const budget::StageCost& s) {
      return s.longestPath ? ojson(budget::cycles(*s.longestPath, r.throughput)) : ojson(nullptr);
    };
    ojson program = {
        {"program", p.program},
        {"passes", p.passes},
        {"sourceDigest", p.sourceDigest},
        {"fragmentCycles", cycles(p.cost.fragment)},
        {"fragmentShortestCycles", budget::cycles(p.cost.fragment.shortestPath, r.throughput)},
        {"vertexCycles", cycles(p.cost.vertex)},
        {"textureSamples", p.cost.fragment.textureSamples},
        {"branches", p.cost.fragment.branches},
        {"loops", p.cost.fragment.loops},
        {"uniformVectors",
         {p.cost.vertex.resources.uniformVectors, p.cost.fragment.resources.uniformVectors}},
        {"varyingVectors", p.cost.fragment.resources.varyingVectors},
        {"samplers", p.cost.fragment.resources.samplers},
        {"mediumpShare", p.cost.fragment.mediumpShare()},
        {"arithmeticOps", p.arithmetic},
        {"unspecializedArithmeticOps",
         p.unspecializedArithmetic ? ojson(*p.unspecializedArithmetic) : ojson(nullptr)},
        {"unspecializedFragmentCycles",
         p.unspecializedFragmentCycles ? ojson(*p.unspecializedFragmentCycles) : ojson(nullptr)},
        {"precisionWarnings", p.cost.fragment.precisionWarnings},
        {"limits", lines},
        {"verdict", p.verdict.pass() ? "PASS" : "OVER"},
        {"model",
         {{"vertex", modelStageJson(p.cost.vertex, r.throughput)},
          {"fragment", modelStageJson(p.cost.fragment, r.throughput)}}}};
    if (p.mesa) program["mesa"] = mesaJson(*p.mesa);
    programs.push_back(program);
  }
  ojson passes = ojson::array();
  for (const auto& row : r.frame.rows)
    passes.push_back({{"pass", row.pass},
                      {"program", row.program},
                      {"fragmentsPerPixel", row.scale},
                      {"cyclesPerPixel", row.cyclesPerPixel},
                      {"samplesPerPixel", row.samplesPerPixel},
                      {"bytes", bytesJson(row.bytes)}});
  ojson frameLines = ojson::array();
  for (const auto& l : r.frameVerdict.lines)
    frameLines.push_back(
        {{"limit", l.limit}, {"value", l.value}, {"maximum", l.maximum}, {"pass", l.pass()}});
  return {{"config", r.config},
          {"profile", r.profile},
          {"backend", backendJson(r.backend)},
          {"programs", programs},
          {"frame",
           {{"cyclesPerPixel", r.frame.cyclesPerPixel},
            {"samplesPerPixel", r.frame.samplesPerPixel},
            {"bytesPerFrame", r.frame.traffic.bytesPerFrame()},
            {"bytes", bytesJson(r.frame.traffic.frame)},
            {"renderPasses", r.frame.traffic.renderPasses},
            {"whatIf",
             {{"multisampledRenderToTexture",
               r.frame.traffic.multisampledStores > 0
                   ? ojson(r.frame.traffic.bytesWithMultisampledRenderToTexture())
                   : ojson(nullptr)}}},
            {"fps",
             {{"alu", finiteOrNull(r.frame.fps.alu)},
              {"bandwidth", finiteOrNull(r.frame.fps.bandwidth)},
              {"estimate", finiteOrNull(r.frame.fps.estimate())}}},
            {"bandwidthGBps", r.device.bandwidthGBps},
            {"passes", passes},
            {"limits", frameLines}}},
          {"over", r.overMessages},
          {"verdict", r.pass() ? "PASS" : "OVER"}};
}

}  // namespace jcf::report
