#include "pipeline/render_passes.h"

#include <set>

#include "jcf/bundle/pass_queries.h"

namespace jcf::pipeline {
namespace {

using bundle::Pass;
using bundle::PassKind;
using bundle::sameAttachments;

bool continues(const Pass& open, const Pass& next) {
  return open.kind != PassKind::Resolve && next.kind != PassKind::Resolve &&
         sameAttachments(open, next) && !bundle::clearsAnything(next);
}

// What a pass needs from memory as it starts: its inputs, the sources it resolves, the
// attachments it keeps (loaded) and the depth it tests against without clearing.
std::set<std::uint32_t> needs(const Pass& p) {
  std::set<std::uint32_t> out;
  for (const auto& in : p.inputs) out.insert(in.target);
  for (const auto& r : p.resolves) out.insert(r.source);
  for (const auto& a : p.colorTargets)
    if (a.clear == bundle::ColorClear::Keep) out.insert(a.target);
  if (p.depthTarget != bundle::kNoIndex && !p.clearDepth) out.insert(p.depthTarget);
  return out;
}

// Whether any pass from `from` on needs `target` before something clears or overwrites it.
bool neededLater(const bundle::Bundle& b, std::uint32_t target, std::size_t from) {
  for (std::size_t i = from; i < b.passes.size(); ++i) {
    const Pass& p = b.passes[i];
    if (needs(p).count(target)) return true;
    for (const auto& r : p.resolves)
      if (r.destination == target) return false;
    for (const auto& a : p.colorTargets)
      if (a.target == target) return false;  // cleared: needs() saw no Keep
    if (p.depthTarget == target) return false;
  }
  return false;
}

std::vector<std::uint32_t> discards(const bundle::Bundle& b, const bundle::RenderPass& group) {
  std::vector<std::uint32_t> out;
  const std::size_t after = group.firstPass + group.passCount;
  for (std::uint32_t t : bundle::discardableTargets(b.passes[group.firstPass]))
    if (b.targets[t].role != bundle::TargetRole::Output && !neededLater(b, t, after))
      out.push_back(t);
  return out;
}

}  // namespace

std::vector<bundle::RenderPass> planRenderPasses(const bundle::Bundle& bundle) {
  std::vector<bundle::RenderPass> groups;
  for (std::size_t i = 0; i < bundle.passes.size(); ++i) {
    if (!groups.empty() && continues(bundle.passes[groups.back().firstPass], bundle.passes[i])) {
      ++groups.back().passCount;
      continue;
    }
    groups.push_back({static_cast<std::uint32_t>(i), 1, {}});
  }
  for (auto& g : groups) g.invalidate = discards(bundle, g);
  return groups;
}

}  // namespace jcf::pipeline
