#include "translation_sample.h"

#include "jcf_generator.h"

namespace jcf::translation {

std::vector<std::pair<std::string, std::string>> translationSample() {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::uint64_t seed = 1; seed <= JCF_TRANSLATION_CONFIGS; ++seed)
    out.emplace_back("seed " + std::to_string(seed), property::generateJcf(seed).dump(2));
  return out;
}

}  // namespace jcf::translation
