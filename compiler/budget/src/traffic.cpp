#include "jcf/budget/traffic.h"

#include <algorithm>
#include <set>

#include "jcf/bundle/pass_queries.h"
#include "jcf/bundle/target_size.h"

namespace jcf::budget {
namespace {

using bundle::Pass;

// Walks the render passes with what each target holds: defined (written since its last
// invalidation) or not.
class TrafficWalk {
 public:
  TrafficWalk(const bundle::Bundle& b, const Profile& p) : b_(b), p_(p) {}

  // The frame repeats: what the previous frame left undefined is the start of this one, so the
  // frame is walked once to learn that and once to count.
  FrameTraffic run() {
    out_.passes.assign(b_.passes.size(), {});
    walk();
    out_.passes.assign(b_.passes.size(), {});
    out_.multisampledStores = 0;
    walk();
    for (const Bytes& pass : out_.passes) out_.frame += pass;
    out_.renderPasses = b_.renderPasses.size();
    return out_;
  }

 private:
  double bytes(std::uint32_t target) const { return targetBytes(b_.targets[target], p_); }

  void walk() {
    for (const bundle::RenderPass& group : b_.renderPasses) {
      const Pass& first = b_.passes[group.firstPass];
      if (first.kind == bundle::PassKind::Resolve)
        costResolve(group, first);
      else
        costDraws(group);
      for (std::uint32_t t : group.invalidate) undefined_.insert(t);
    }
  }

  void costResolve(const bundle::RenderPass& group, const Pass& pass) {
    Bytes& at = out_.passes[group.firstPass];
    for (const bundle::Resolve& r : pass.resolves) {
      at.resolveRead += bytes(r.source);
      at.resolveWrite += bytes(r.destination);
      undefined_.erase(r.destination);
    }
  }

  // The attachments' loads and stores, and each texture the render pass samples, once.
  void costDraws(const bundle::RenderPass& group) {
    const std::uint32_t last = group.firstPass + group.passCount - 1;
    const Pass& first = b_.passes[group.firstPass];
    for (std::uint32_t target : bundle::attachmentsOf(first)) {
      const bool cleared = clearedBy(first, target);
      if (!cleared && !undefined_.count(target)) out_.passes[group.firstPass].load += bytes(target);
      const bool written = writtenIn(group, target);
      if (written && std::find(group.invalidate.begin(), group.invalidate.end(), target) ==
                         group.invalidate.end()) {
        out_.passes[last].store += bytes(target);
        if (b_.targets[target].samples > 1) out_.multisampledStores += bytes(target);
      }
      if (written) undefined_.erase(target);
    }
    std::set<std::uint32_t> fetched;
    for (std::uint32_t i = group.firstPass; i <= last; ++i)
      for (const auto& in : b_.passes[i].inputs)
        if (fetched.insert(in.target).second) out_.passes[i].textureRead += bytes(in.target);
  }

  static bool clearedBy(const Pass& p, std::uint32_t target) {
    if (p.depthTarget == target) return p.clearDepth;
    for (const auto& a : p.colorTargets)
      if (a.target == target) return a.clear != bundle::ColorClear::Keep;
    return false;
  }

  bool writtenIn(const bundle::RenderPass& group, std::uint32_t target) const {
    for (std::uint32_t i = group.firstPass; i < group.firstPass + group.passCount; ++i)
      if (bundle::writes(b_.passes[i], target)) return true;
    return false;
  }

  const bundle::Bundle& b_;
  const Profile& p_;
  std::set<std::uint32_t> undefined_;
  FrameTraffic out_;
};

}  // namespace

Bytes& Bytes::operator+=(const Bytes& o) {
  load += o.load;
  store += o.store;
  resolveRead += o.resolveRead;
  resolveWrite += o.resolveWrite;
  textureRead += o.textureRead;
  return *this;
}

double targetBytes(const bundle::Target& t, const Profile& profile) {
  return static_cast<double>(
      bundle::targetBytes(t, profile.frame.referenceWidth, profile.frame.referenceHeight));
}

FrameTraffic frameTraffic(const bundle::Bundle& bundle, const Profile& profile) {
  return TrafficWalk(bundle, profile).run();
}

}  // namespace jcf::budget
