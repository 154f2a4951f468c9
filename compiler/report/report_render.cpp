#include <cmath>
#include <cstdio>

#include "plan/frame_plan.h"
#include "report/budget_report.h"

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

std::string frameLine(const BudgetReport& r, const budget::Profile* = nullptr) {
  std::string out = "frame: " + fixed(r.frame.cyclesPerPixel) + " cycles/pixel, " +
                    fixed(r.frame.samplesPerPixel) + " texture samples/pixel over " +
                    std::to_string(r.frame.rows.size()) + " passes";
  for (const auto& line : r.frameVerdict.lines)
    out += "; " + line.limit + " " + fixed(line.value) + " of " + fixed(line.maximum, 0) +
           (line.pass() ? " PASS" : " OVER");
  return out;
}

}  // namespace

std::string renderText(const BudgetReport& r) {
  std::vector<std::vector<std::string>> rows{{std::begin(kHeader), std::end(kHeader)}};
  std::vector<std::size_t> widths(rows[0].size());
  for (const auto& p : r.programs) rows.push_back(asVector(cellsOf(p, r.throughput)));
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
  out += "  " + frameLine(r) + "\n";
  for (const auto& m : r.overMessages) out += "  OVER " + m + "\n";
  out += std::string("  ") + (r.pass() ? "PASS" : "OVER BUDGET") + "\n";
  return out;
}

std::string renderMarkdown(const BudgetReport& r) {
  std::string out = "# Budget: " + r.config + " on profile `" + r.profile + "`\n\n";
  out +=
      "Cycles per fragment on the longest path (Valhall-class weights, `docs/budget.md`); "
      "*unspecialized* is the same uber-shader with every specialization constant as a "
      "uniform.\n\n|";
  for (const char* h : kHeader) out += std::string(" ") + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < std::size(kHeader); ++i) out += "---|";
  out += "\n";
  for (const auto& p : r.programs) {
    out += "|";
    for (const auto& cell : asVector(cellsOf(p, r.throughput))) out += " " + cell + " |";
    out += "\n";
  }
  out += "\n**" + frameLine(r) + "**\n\n";
  out +=
      "| pass | program | fragments/pixel | cycles/pixel | samples/pixel "
      "|\n|---|---|---|---|---|\n";
  for (const auto& row : r.frame.rows)
    out += "| " + row.pass + " | " + row.program + " | " + fixed(row.scale, 3) + " | " +
           fixed(row.cyclesPerPixel, 2) + " | " + fixed(row.samplesPerPixel, 2) + " |\n";
  out += "\n";
  for (const auto& m : r.overMessages) out += "- **OVER** " + m + "\n";
  out += std::string("\nVerdict: **") + (r.pass() ? "PASS" : "OVER BUDGET") + "**\n";
  return out;
}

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
    programs.push_back(
        {{"program", p.program},
         {"passes", p.passes},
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
         {"verdict", p.verdict.pass() ? "PASS" : "OVER"}});
  }
  ojson passes = ojson::array();
  for (const auto& row : r.frame.rows)
    passes.push_back({{"pass", row.pass},
                      {"program", row.program},
                      {"fragmentsPerPixel", row.scale},
                      {"cyclesPerPixel", row.cyclesPerPixel},
                      {"samplesPerPixel", row.samplesPerPixel}});
  ojson frameLines = ojson::array();
  for (const auto& l : r.frameVerdict.lines)
    frameLines.push_back(
        {{"limit", l.limit}, {"value", l.value}, {"maximum", l.maximum}, {"pass", l.pass()}});
  return {{"config", r.config},
          {"profile", r.profile},
          {"programs", programs},
          {"frame",
           {{"cyclesPerPixel", r.frame.cyclesPerPixel},
            {"samplesPerPixel", r.frame.samplesPerPixel},
            {"passes", passes},
            {"limits", frameLines}}},
          {"over", r.overMessages},
          {"verdict", r.pass() ? "PASS" : "OVER"}};
}

}  // namespace jcf::report
