#pragma once
// The render-pass plan of an assembled bundle (its passes final, after reconciling): which
// passes share one framebuffer bind, and what each render pass discards at its end. The model
// is Filament's FrameGraph compile step: each target's last reader is known once the pass list
// is, so a tile-based GPU is told what it need not write back.

#include <vector>

#include "jcf/bundle/bundle.h"

namespace jcf::pipeline {

// Groups consecutive passes that draw into the same attachments, where the later ones clear
// nothing, into one render pass; a resolve is one on its own. Each render pass invalidates the
// attachments (a resolve: its multisampled sources) that no later pass reads, resolves or draws
// over without clearing first; the output never.
std::vector<bundle::RenderPass> planRenderPasses(const bundle::Bundle& bundle);

}  // namespace jcf::pipeline
