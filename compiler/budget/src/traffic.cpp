#include "jcf/budget/traffic.h"

#include <algorithm>
#include <set>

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
        resolve(group, first);
      else
        draw(group);
      for (std::uint32_t t : group.invalidate) undefined_.insert(t);
    }
  }

  void resolve(const bundle::RenderPass& group, const Pass& pass) {
    Bytes& at = out_.passes[group.firstPass];
    for (const bundle::Resolve& r : pass.resolves) {
      at.resolveRead += bytes(r.source);
      at.resolveWrite += bytes(r.destination);
      undefined_.erase(r.destination);
    }
  }

  void draw(const bundle::RenderPass& group) {
    const std::uint32_t last = group.firstPass + group.passCount - 1;
    const Pass& first = b_.passes[group.firstPass];
    std::vector<std::pair<std::uint32_t, bool>> attachments;  // target, cleared by the first pass
    for (const auto& a : first.colorTargets)
      attachments.push_back({a.target, a.clear != bundle::ColorClear::Keep});
    if (first.depthTarget != bundle::kNoIndex)
      attachments.push_back({first.depthTarget, first.clearDepth});
    for (const auto& [target, cleared] : attachments) {
      if (!cleared && !undefined_.count(target)) out_.passes[group.firstPass].load += bytes(target);
      if (written(group, target) && std::find(group.invalidate.begin(), group.invalidate.end(),
                                              target) == group.invalidate.end())
        out_.passes[last].store += bytes(target);
      if (cleared || written(group, target)) undefined_.erase(target);
    }
    std::set<std::uint32_t> fetched;
    for (std::uint32_t i = group.firstPass; i <= last; ++i)
      for (const auto& in : b_.passes[i].inputs)
        if (fetched.insert(in.target).second) out_.passes[i].textureRead += bytes(in.target);
  }

  // Colour attachments are written by every draw; depth where a pass clears or writes it.
  bool written(const bundle::RenderPass& group, std::uint32_t target) const {
    for (std::uint32_t i = group.firstPass; i < group.firstPass + group.passCount; ++i) {
      const Pass& p = b_.passes[i];
      for (const auto& a : p.colorTargets)
        if (a.target == target) return true;
      if (p.depthTarget == target && (p.depthWrite || p.clearDepth)) return true;
    }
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
  double w = t.fixedSize, h = t.fixedSize;
  if (t.fixedSize == 0) {
    const std::uint32_t d = std::max<std::uint32_t>(1, t.sizeDivisor);
    w = std::max<std::uint32_t>(1, profile.frame.referenceWidth / d);
    h = std::max<std::uint32_t>(1, profile.frame.referenceHeight / d);
  }
  return w * h * bundle::bytesPerTexel(t.format) * std::max<std::uint32_t>(1, t.samples);
}

FrameTraffic frameTraffic(const bundle::Bundle& bundle, const Profile& profile) {
  return TrafficWalk(bundle, profile).run();
}

}  // namespace jcf::budget
