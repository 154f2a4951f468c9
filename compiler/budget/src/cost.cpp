#include "jcf/budget/cost.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <glslang/SPIRV/spirv.hpp>
#include <limits>

#include "instruction_cost.h"
#include "module.h"

namespace jcf::budget {

using detail::Insn;
using detail::Module;
using detail::Type;
using detail::TypeKind;

PipeCounts& PipeCounts::operator+=(const PipeCounts& o) {
  fma += o.fma;
  cvt += o.cvt;
  sfu += o.sfu;
  texture += o.texture;
  loadStore += o.loadStore;
  varying += o.varying;
  return *this;
}

PipeCounts PipeCounts::operator*(double f) const {
  PipeCounts r = *this;
  r.fma *= f;
  r.cvt *= f;
  r.sfu *= f;
  r.texture *= f;
  r.loadStore *= f;
  r.varying *= f;
  return r;
}

namespace {

struct PipeCycles {
  const char* name;
  double value;
};

std::vector<PipeCycles> pipeCycles(const PipeCounts& c, const Throughput& t) {
  if (t.sharedArithmetic)
    return {{"fma", c.fma / t.fma + c.cvt / t.cvt + c.sfu / t.sfu},
            {"texture", c.texture / t.texture},
            {"load/store", c.loadStore / t.loadStore},
            {"varying", c.varying / t.varying}};
  return {{"fma", c.fma / t.fma},
          {"cvt", c.cvt / t.cvt},
          {"sfu", c.sfu / t.sfu},
          {"texture", c.texture / t.texture},
          {"load/store", c.loadStore / t.loadStore},
          {"varying", c.varying / t.varying}};
}

}  // namespace

double cycles(const PipeCounts& c, const Throughput& t) {
  double best = 0;
  for (const auto& p : pipeCycles(c, t)) best = std::max(best, p.value);
  return best;
}

std::string boundPipe(const PipeCounts& c, const Throughput& t) {
  const char* name = "none";
  double best = 0;
  for (const auto& p : pipeCycles(c, t))
    if (p.value > best) {
      best = p.value;
      name = p.name;
    }
  return name;
}

namespace {

// Combines two counts pipe by pipe (min or max): each pipe's extreme path is its own.
template <typename Pick>
PipeCounts perPipe(const PipeCounts& a, const PipeCounts& b, Pick pick) {
  return PipeCounts{pick(a.fma, b.fma),
                    pick(a.cvt, b.cvt),
                    pick(a.sfu, b.sfu),
                    pick(a.texture, b.texture),
                    pick(a.loadStore, b.loadStore),
                    pick(a.varying, b.varying)};
}

bool isArithmetic(const PipeCounts& c) { return c.fma + c.cvt + c.sfu > 0; }

// ES uniform vector rules: scalar/vecN 1, matCxR C, arrays times length, structs summed.
std::uint32_t vectorsOf(const Module& m, std::uint32_t typeId) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 1;
  const Type& t = it->second;
  switch (t.kind) {
    case TypeKind::Matrix:
      return t.count;
    case TypeKind::Array:
      return t.count * vectorsOf(m, t.elem);
    case TypeKind::Struct: {
      std::uint32_t s = 0;
      for (auto mem : t.members) s += vectorsOf(m, mem);
      return s;
    }
    default:
      return 1;
  }
}

std::uint32_t arrayCount(const Module& m, std::uint32_t typeId) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 1;
  if (it->second.kind == TypeKind::Array) return it->second.count * arrayCount(m, it->second.elem);
  return 1;
}

// std140 byte size of a member type, from its decorations where present.
std::uint32_t std140Size(const Module& m, std::uint32_t typeId, std::uint32_t matrixStride) {
  auto it = m.types.find(typeId);
  if (it == m.types.end()) return 4;
  const Type& t = it->second;
  switch (t.kind) {
    case TypeKind::Vector:
      return 4 * t.count;
    case TypeKind::Matrix:
      return (matrixStride ? matrixStride : 16) * t.count;
    case TypeKind::Array: {
      auto s = m.arrayStride.find(typeId);
      const std::uint32_t stride = s != m.arrayStride.end() ? s->second : 16;
      return stride * t.count;
    }
    case TypeKind::Struct: {
      std::uint32_t end = 0;
      for (std::uint32_t i = 0; i < t.members.size(); ++i) {
        auto off = m.memberOffset.find({typeId, i});
        auto ms = m.matrixStride.find({typeId, i});
        const std::uint32_t o = off != m.memberOffset.end() ? off->second : end;
        end = std::max(
            end, o + std140Size(m, t.members[i], ms != m.matrixStride.end() ? ms->second : 0));
      }
      return (end + 15u) / 16u * 16u;
    }
    default:
      return 4;
  }
}

struct BlockInfo {
  PipeCounts cost;
  std::vector<std::size_t> succ;
  double repeat = 1;  // product of the trip counts of the loops around it
  bool exit = false;  // ends in a return / kill
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Constant trip count of the loop whose header is |header| (index into |blocks|), if the
// loop has the shape `for (i = c0; i <op> c1; i += c2)`.
struct Trips {
  double count = 1;
  std::size_t exitTest = 0;  // block whose conditional branch leaves the loop
};

std::optional<Trips> tripCount(const Module& m, const detail::Function& f, std::size_t header,
                               const std::map<std::uint32_t, std::size_t>& index) {
  const detail::Block& h = f.blocks[header];
  const std::uint32_t mergeLabel = h.merge->operand(1);
  // The exit test: the conditional branch in the header or its single successor.
  std::vector<std::size_t> candidates{header};
  const Insn* term = h.body.back();
  if (term->op == spv::OpBranch) {
    auto it = index.find(term->operand(1));
    if (it != index.end()) candidates.push_back(it->second);
  }
  for (std::size_t c : candidates) {
    const Insn* t = f.blocks[c].body.back();
    if (t->op != spv::OpBranchConditional) continue;
    if (t->operand(2) != mergeLabel && t->operand(3) != mergeLabel) continue;
    auto cond = m.def.find(t->operand(1));
    if (cond == m.def.end()) return std::nullopt;
    const Insn& cmp = *cond->second;
    if (cmp.count < 5) return std::nullopt;
    std::uint32_t phiId = cmp.operand(3), limitId = cmp.operand(4);
    bool swapped = false;
    if (m.constants.count(phiId) != 0) {
      std::swap(phiId, limitId);
      swapped = true;
    }
    auto phiDef = m.def.find(phiId);
    if (m.constants.count(limitId) == 0 || phiDef == m.def.end() ||
        phiDef->second->op != spv::OpPhi)
      return std::nullopt;
    const Insn& phi = *phiDef->second;
    std::optional<double> init, step;
    for (std::uint32_t i = 3; i + 1 < phi.count; i += 2) {
      const std::uint32_t v = phi.operand(i);
      if (m.constants.count(v) != 0) {
        init = static_cast<std::int32_t>(m.constants.at(v));
        continue;
      }
      auto d = m.def.find(v);
      if (d == m.def.end()) return std::nullopt;
      const Insn& upd = *d->second;
      if ((upd.op == spv::OpIAdd || upd.op == spv::OpISub) &&
          (upd.operand(3) == phiId || upd.operand(4) == phiId)) {
        const std::uint32_t other = upd.operand(3) == phiId ? upd.operand(4) : upd.operand(3);
        if (m.constants.count(other) == 0) return std::nullopt;
        double s = static_cast<std::int32_t>(m.constants.at(other));
        step = upd.op == spv::OpISub ? -s : s;
      } else {
        return std::nullopt;
      }
    }
    if (!init || !step || *step == 0) return std::nullopt;
    const double limit = static_cast<std::int32_t>(m.constants.at(limitId));
    (void)swapped;
    bool inclusive = cmp.op == spv::OpSLessThanEqual || cmp.op == spv::OpULessThanEqual ||
                     cmp.op == spv::OpSGreaterThanEqual || cmp.op == spv::OpUGreaterThanEqual;
    if (t->operand(2) == mergeLabel) inclusive = !inclusive;  // exit condition: negated test
    const double span = *step > 0 ? limit - *init : *init - limit;
    const double trips =
        inclusive ? std::floor(span / std::abs(*step)) + 1.0 : std::ceil(span / std::abs(*step));
    return Trips{std::max(1.0, trips), c};  // the body runs at least once
  }
  return std::nullopt;
}

}  // namespace

StageCost analyzeStage(const std::vector<std::uint32_t>& words, Stage stage,
                       std::string_view essl) {
  StageCost sc;
  sc.stage = stage;
  sc.spirvBytes = words.size() * sizeof(std::uint32_t);
  sc.esslBytes = essl.size();
  Module m;
  sc.error = detail::parse(words, m);
  if (!sc.error.empty()) {
    sc.longestPath = PipeCounts{};
    return sc;
  }
  detail::InstructionCosts an(m, stage);

  // Total cost of a function body (used for calls; conservative: every block once).
  std::map<std::uint32_t, PipeCounts> calleeTotals;
  std::function<PipeCounts(std::uint32_t)> calleeCost;
  std::set<std::uint32_t> inProgress;
  StageCost scratch;
  calleeCost = [&](std::uint32_t fid) -> PipeCounts {
    auto done = calleeTotals.find(fid);
    if (done != calleeTotals.end()) return done->second;
    auto f = m.functions.find(fid);
    if (f == m.functions.end() || inProgress.count(fid) != 0) return {};
    inProgress.insert(fid);
    PipeCounts total;
    for (const auto& b : f->second.blocks)
      for (const Insn* in : b.body) total += an.cost(*in, scratch, calleeCost);
    inProgress.erase(fid);
    return calleeTotals[fid] = total;
  };

  const detail::Function& f = m.functions.at(m.entry);
  const std::size_t nb = f.blocks.size();
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < nb; ++i) index[f.blocks[i].label] = i;

  std::vector<BlockInfo> info(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    for (const Insn* in : f.blocks[i].body) {
      const PipeCounts c = an.cost(*in, sc, calleeCost);
      info[i].cost += c;
      if (isArithmetic(c) && m.relaxed.count(in->id) != 0) sc.mediumpOps += c.arithmetic();
      if (in->op == spv::OpBranchConditional || in->op == spv::OpSwitch) sc.branches++;
      if (in->op == spv::OpLoopMerge) sc.loops++;
    }
    const Insn* t = f.blocks[i].body.empty() ? nullptr : f.blocks[i].body.back();
    auto addSucc = [&](std::uint32_t label) {
      auto it = index.find(label);
      if (it == index.end()) return;
      if (it->second > i) {
        info[i].succ.push_back(it->second);
        return;
      }
      // An edge to an earlier block is a loop back edge (blocks are in dominance order):
      // the path continues at the loop's merge block instead.
      const Insn* mg = f.blocks[it->second].merge;
      if (mg != nullptr && mg->op == spv::OpLoopMerge) {
        auto merge = index.find(mg->operand(1));
        if (merge != index.end() && merge->second > i) info[i].succ.push_back(merge->second);
      }
    };
    if (t != nullptr) {
      info[i].exit = t->op == spv::OpReturn || t->op == spv::OpReturnValue ||
                     t->op == spv::OpKill || t->op == spv::OpUnreachable ||
                     t->op == spv::OpTerminateInvocation;
      if (t->op == spv::OpBranch) addSucc(t->operand(1));
      if (t->op == spv::OpBranchConditional) {
        addSucc(t->operand(2));
        addSucc(t->operand(3));
      }
      if (t->op == spv::OpSwitch) {
        addSucc(t->operand(2));
        for (std::uint32_t k = 4; k < t->count; k += 2) addSucc(t->operand(k));
      }
    }
    sc.total += info[i].cost;
  }
  sc.arithmeticOps = sc.total.arithmetic();

  // Loops: blocks of the loop construct (reachable from the header without passing the
  // merge block) repeat trip-count times; unknown trip count -> longest path unbounded.
  for (std::size_t h = 0; h < nb; ++h) {
    const Insn* mg = f.blocks[h].merge;
    if (mg == nullptr || mg->op != spv::OpLoopMerge) continue;
    const auto trips = tripCount(m, f, h, index);
    if (!trips) sc.unboundedLoops++;
    const std::size_t mergeIdx = index.count(mg->operand(1)) ? index.at(mg->operand(1)) : nb;
    if (trips) {
      // A constant trip count >= 1: no path skips the body.
      auto& succ = info[trips->exitTest].succ;
      succ.erase(std::remove(succ.begin(), succ.end(), mergeIdx), succ.end());
    }
    std::vector<bool> seen(nb, false);
    std::vector<std::size_t> stack{h};
    while (!stack.empty()) {
      const std::size_t b = stack.back();
      stack.pop_back();
      if (b == mergeIdx || seen[b]) continue;
      seen[b] = true;
      info[b].repeat *= trips ? trips->count : 1.0;
      for (std::size_t s : info[b].succ) stack.push_back(s);
    }
  }

  // Shortest / longest path over the acyclic CFG, per pipe (forward edges only, so index
  // order is a topological order).
  const double inf = std::numeric_limits<double>::infinity();
  auto pathPerPipe = [&](bool longest) {
    std::vector<PipeCounts> best(nb);
    std::vector<bool> reached(nb, false);
    reached[0] = true;
    best[0] = info[0].cost * info[0].repeat;
    PipeCounts exit;
    bool exitSet = false;
    auto pick = [&](double a, double b) { return longest ? std::max(a, b) : std::min(a, b); };
    for (std::size_t i = 0; i < nb; ++i) {
      if (!reached[i]) continue;
      if (info[i].exit) {
        if (!exitSet) {
          exit = best[i];
          exitSet = true;
        } else {
          exit = perPipe(exit, best[i], pick);
        }
      }
      for (std::size_t s : info[i].succ) {
        PipeCounts cand = best[i];
        cand += info[s].cost * info[s].repeat;
        if (!reached[s]) {
          best[s] = cand;
          reached[s] = true;
        } else {
          best[s] = perPipe(best[s], cand, pick);
        }
      }
    }
    return exit;
  };
  (void)inf;
  sc.shortestPath = pathPerPipe(false);
  if (sc.unboundedLoops == 0) sc.longestPath = pathPerPipe(true);

  // Resources.
  std::set<std::uint32_t> usedVars;
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        std::uint32_t ptr = 0;
        if (in->op == spv::OpLoad || in->op == spv::OpAccessChain ||
            in->op == spv::OpInBoundsAccessChain)
          ptr = in->operand(3);
        if (in->op == spv::OpStore) ptr = in->operand(1);
        if (ptr != 0) {
          const std::uint32_t root = an.rootVariable(ptr);
          if (root != 0) usedVars.insert(root);
        }
      }
  for (const auto& [var, sclass] : m.variables) {
    const std::uint32_t ptrType = m.typeOf.count(var) ? m.typeOf.at(var) : 0;
    const Type* pt = an.type(ptrType);
    if (pt == nullptr) continue;
    const std::uint32_t valueType = pt->elem;
    const bool builtin = m.builtin.count(var) != 0 || [&] {
      const Type* st = an.type(valueType);
      return st != nullptr && st->kind == TypeKind::Struct &&
             m.memberBuiltin.count({valueType, 0}) != 0;
    }();
    const bool used = usedVars.count(var) != 0;
    if (sclass == spv::StorageClassUniformConstant && used) {
      if (an.isOpaque(valueType))
        sc.resources.samplers += arrayCount(m, valueType);
      else
        sc.resources.uniformVectors += vectorsOf(m, valueType);
    }
    if (sclass == spv::StorageClassUniform && used) {
      sc.resources.uniformBlocks++;
      std::uint32_t structType = valueType;
      while (an.type(structType) && an.type(structType)->kind == TypeKind::Array)
        structType = an.type(structType)->elem;
      sc.resources.maxUniformBlockSize =
          std::max(sc.resources.maxUniformBlockSize, std140Size(m, structType, 0));
    }
    if (!builtin && used) {
      if ((stage == Stage::Vertex && sclass == spv::StorageClassOutput) ||
          (stage == Stage::Fragment && sclass == spv::StorageClassInput))
        sc.resources.varyingVectors += vectorsOf(m, valueType);
      if (stage == Stage::Fragment && sclass == spv::StorageClassOutput)
        sc.resources.drawBuffers += arrayCount(m, valueType);
    }
  }

  // Precision: backward slice of what is stored to gl_Position / gl_FragDepth.
  auto isRelaxedValue = [&](std::uint32_t id) { return m.relaxed.count(id) != 0; };
  std::vector<std::pair<std::uint32_t, std::string>> roots;
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        if (in->op != spv::OpStore) continue;
        const std::uint32_t root = an.rootVariable(in->operand(1));
        std::uint32_t bi = m.builtin.count(root) ? m.builtin.at(root) : ~0u;
        if (bi == ~0u) {
          // gl_PerVertex block: the access chain's first index selects the member.
          auto d = m.def.find(in->operand(1));
          const std::uint32_t vt = an.type(m.typeOf.count(root) ? m.typeOf.at(root) : 0)
                                       ? an.type(m.typeOf.at(root))->elem
                                       : 0;
          if (d != m.def.end() && d->second->op == spv::OpAccessChain && d->second->count > 4 &&
              m.constants.count(d->second->operand(4))) {
            auto mb = m.memberBuiltin.find({vt, m.constants.at(d->second->operand(4))});
            if (mb != m.memberBuiltin.end()) bi = mb->second;
          }
        }
        if (bi == spv::BuiltInPosition) roots.push_back({in->operand(2), "gl_Position"});
        if (bi == spv::BuiltInFragDepth) roots.push_back({in->operand(2), "gl_FragDepth"});
      }
  for (const auto& [value, what] : roots) {
    std::set<std::uint32_t> seen;
    std::vector<std::uint32_t> stack{value};
    std::uint32_t bad = 0;
    while (!stack.empty() && bad == 0) {
      const std::uint32_t id = stack.back();
      stack.pop_back();
      if (!seen.insert(id).second) continue;
      auto d = m.def.find(id);
      if (d == m.def.end()) continue;
      const Insn& in = *d->second;
      if (in.op == spv::OpConstant || in.op == spv::OpConstantComposite ||
          in.op == spv::OpVariable || in.op == spv::OpLabel || in.op == spv::OpFunction)
        continue;
      if (isRelaxedValue(id) && in.type != 0) {
        bad = id;
        break;
      }
      const std::uint32_t first = (in.type != 0 ? 1u : 0u) + (in.id != 0 ? 1u : 0u) + 1u;
      for (std::uint32_t i = first; i < in.count; ++i)
        if (m.def.count(in.w[i]) != 0) stack.push_back(in.w[i]);
    }
    if (bad != 0) {
      const std::string nm = m.names.count(bad) ? " ('" + m.names.at(bad) + "')" : "";
      sc.precisionWarnings.push_back("mediump value %" + std::to_string(bad) + nm + " flows into " +
                                     what);
    }
  }
  // Depth texture samples: a sample from a depth image or a sampler named *depth* must be
  // highp, and so must the arithmetic it feeds directly (up to the first comparison).
  for (const auto& [fid, fn] : m.functions)
    for (const auto& b : fn.blocks)
      for (const Insn* in : b.body) {
        if (in->op < spv::OpImageSampleImplicitLod ||
            in->op > spv::OpImageSampleProjDrefExplicitLod)
          continue;
        std::uint32_t sampledImage = in->operand(3);
        auto d = m.def.find(sampledImage);
        std::uint32_t var = 0;
        if (d != m.def.end() && d->second->op == spv::OpLoad)
          var = an.rootVariable(d->second->operand(3));
        const std::string name = m.names.count(var) ? lower(m.names.at(var)) : "";
        const Type* vt = an.type(m.typeOf.count(var) ? m.typeOf.at(var) : 0);
        const Type* st = vt ? an.type(vt->elem) : nullptr;
        const Type* it = st && st->kind == TypeKind::SampledImage ? an.type(st->elem) : nullptr;
        const bool depth = name.find("depth") != std::string::npos || (it && it->imageDepth == 1);
        if (!depth) continue;
        if (isRelaxedValue(in->id) || isRelaxedValue(var)) {
          sc.precisionWarnings.push_back("mediump sample of depth texture '" +
                                         (m.names.count(var) ? m.names.at(var) : "?") + "'");
        }
      }
  return sc;
}

ProgramCost analyzeProgram(std::string name, const std::vector<std::uint32_t>& vertexWords,
                           const std::vector<std::uint32_t>& fragmentWords,
                           std::string_view vertexEssl, std::string_view fragmentEssl) {
  ProgramCost p;
  p.name = std::move(name);
  p.vertex = analyzeStage(vertexWords, Stage::Vertex, vertexEssl);
  p.fragment = analyzeStage(fragmentWords, Stage::Fragment, fragmentEssl);
  return p;
}

}  // namespace jcf::budget
