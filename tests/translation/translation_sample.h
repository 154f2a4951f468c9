#pragma once
// The random configs translation validation runs on: JCF_TRANSLATION_CONFIGS seeds of the
// property test's generator (tests/property/jcf_generator.h), from seed 1.

#include <string>
#include <utility>
#include <vector>

namespace jcf::translation {

// (label, JCF text) pairs.
std::vector<std::pair<std::string, std::string>> translationSample();

}  // namespace jcf::translation
