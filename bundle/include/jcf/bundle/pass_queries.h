#pragma once
// What a pass does to its attachments, as the runtime executes it: the one place the planner
// (render passes), the proof (checkExecutable) and the traffic model ask it.

#include <cstdint>
#include <vector>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

// Its colour attachments in order, then its depth target.
inline std::vector<std::uint32_t> attachmentsOf(const Pass& p) {
  std::vector<std::uint32_t> out;
  for (const ColorAttachment& a : p.colorTargets) out.push_back(a.target);
  if (p.depthTarget != kNoIndex) out.push_back(p.depthTarget);
  return out;
}

// What a render pass opened by `first` may discard at its end: its attachments, or, for a
// resolve, the multisampled sources.
inline std::vector<std::uint32_t> discardableTargets(const Pass& first) {
  std::vector<std::uint32_t> out = attachmentsOf(first);
  for (const Resolve& r : first.resolves) out.push_back(r.source);
  return out;
}

// The same framebuffer: the same colour attachments in the same slots, the same depth.
inline bool sameAttachments(const Pass& a, const Pass& b) {
  return attachmentsOf(a) == attachmentsOf(b) && a.colorTargets.size() == b.colorTargets.size();
}

inline bool clearsAnything(const Pass& p) {
  if (p.clearDepth) return true;
  for (const ColorAttachment& a : p.colorTargets)
    if (a.clear != ColorClear::Keep) return true;
  return false;
}

// Whether `target` holds the pass's result afterwards: a colour attachment always (every draw
// writes it), the depth target when cleared or written (GL writes no depth with the test off).
inline bool writes(const Pass& p, std::uint32_t target) {
  for (const ColorAttachment& a : p.colorTargets)
    if (a.target == target) return true;
  return p.depthTarget == target && (p.clearDepth || (p.depthTest && p.depthWrite));
}

}  // namespace jcf::bundle
