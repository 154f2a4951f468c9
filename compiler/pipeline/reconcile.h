#pragma once
// Reconciling the frame plan with the specialized programs. The plan is made before
// specialization; afterwards a program may no longer read a texture the plan feeds it (a shadow
// whose light adds nothing, a blur that folded away). Reconciling drops those inputs, then every
// pass whose results nothing reads any more, then the targets and programs no pass uses: what a
// scene does not need is skipped after specialization too.

#include <map>
#include <string>

#include "jcf/bundle/bundle.h"
#include "plan/frame_plan.h"

namespace jcf::pipeline {

// `programs` maps each request name to its built program. Adds a line to `plan.skipped` for
// everything removed.
void reconcilePlan(plan::FramePlan& plan, const std::map<std::string, bundle::Program>& programs);

}  // namespace jcf::pipeline
