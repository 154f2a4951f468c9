#pragma once
// The bytes one frame moves between a tile-based GPU and DRAM (docs/budget.md "Memory
// traffic"), from the bundle's render passes at the profile's reference resolution. A tiler
// shades a render pass tile by tile on chip; memory sees only
// - loads: each attachment at the start of its render pass, unless the pass clears it or its
//   contents were invalidated (undefined: nothing to load);
// - stores: each attachment the render pass wrote, at its end, unless it invalidates it;
// - resolves: a blit reads every sample of its source and writes the destination;
// - texture reads: each texture the passes of one render pass sample, once (the texture cache
//   serves repeated fetches of one render pass; a later render pass fetches it again).
// tools/trace_traffic applies the same rules to a traced frame, without this code.

#include <cstddef>
#include <vector>

#include "jcf/budget/profile.h"
#include "jcf/bundle/bundle.h"

namespace jcf::budget {

struct Bytes {
  double load = 0, store = 0, resolveRead = 0, resolveWrite = 0, textureRead = 0;
  double total() const { return load + store + resolveRead + resolveWrite + textureRead; }
  Bytes& operator+=(const Bytes& o);
};

struct FrameTraffic {
  std::vector<Bytes> passes;  // parallel to bundle.passes: a render pass's loads on its first
                              // pass, its stores on its last
  Bytes frame;
  std::size_t renderPasses = 0;
  double multisampledStores = 0;  // of frame.store: the samples written back for a blit
  double bytesPerFrame() const { return frame.total(); }
  // What-if, not a path this project ships: with EXT_multisampled_render_to_texture (offered
  // neither by llvmpipe nor by WebGL 2, so untestable here) the samples never leave the tile
  // and the tile writes back its resolved pixels: no sample stores, no blit reads.
  double bytesWithMultisampledRenderToTexture() const {
    return bytesPerFrame() - multisampledStores - frame.resolveRead;
  }
};

FrameTraffic frameTraffic(const bundle::Bundle& bundle, const Profile& profile);

// Bytes of one target (all its samples) at the profile's reference resolution.
double targetBytes(const bundle::Target& target, const Profile& profile);

}  // namespace jcf::budget
