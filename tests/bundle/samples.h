#pragma once
// Sample bundles shared by the tests, the seed writer and the fuzz harness.

#include "jcf/bundle/bundle.h"

namespace jcf::bundle::testing {

// Every field non-default, several lights/targets/passes/programs, unicode in sources, and
// some empty vectors and strings too. Passes validateBundle.
Bundle fullBundle();

// A fixed small bundle (one of everything) for the golden header and the byte-flip sweep.
Bundle smallBundle();

}  // namespace jcf::bundle::testing
