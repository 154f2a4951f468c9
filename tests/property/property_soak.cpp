// jcf_property_soak: the property test's check over many seeds, for long unattended runs
// (bench/property_soak.sh). Writes a tally JSON; exit 0 when every config held the property,
// 1 when some failed, 2 on a usage error, 3 without a GLES context.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "jcf/gles/headless_context.h"
#include "property_run.h"

namespace {

constexpr const char* kUsage =
    "usage: jcf_property_soak [--count N] [--seed S] [--out FILE.json] [--max-shrunk K]\n"
    "  --count N       configs to check (default 10000)\n"
    "  --seed S        seed of the first config; config i uses S + i (default 1)\n"
    "  --out FILE      the tally JSON (default bench/results/property_soak.json)\n"
    "  --max-shrunk K  failure kinds to shrink (default 8)\n";

bool parseNumber(const char* text, unsigned long long& out) {
  char* end = nullptr;
  out = std::strtoull(text, &end, 10);
  return end != text && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  jcf::property::RunOptions options;
  options.count = 10000;
  options.maxShrunk = 8;
  std::string out = "bench/results/property_soak.json";
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    unsigned long long value = 0;
    bool hasValue = i + 1 < argc;
    if (arg == "--out" && hasValue) {
      out = argv[++i];
    } else if ((arg == "--count" || arg == "--seed" || arg == "--max-shrunk") && hasValue &&
               parseNumber(argv[i + 1], value)) {
      ++i;
      if (arg == "--count") options.count = static_cast<int>(value);
      if (arg == "--seed") options.firstSeed = value;
      if (arg == "--max-shrunk") options.maxShrunk = static_cast<int>(value);
    } else {
      std::cerr << "jcf_property_soak: bad argument '" << arg << "'\n" << kUsage;
      return 2;
    }
  }

  std::string error;
  auto context = jcf::gles::HeadlessContext::create(error);
  if (!context) {
    std::cerr << "jcf_property_soak: no headless GLES context: " << error << "\n";
    return 3;
  }
  options.afterEachConfig = [](const jcf::property::RunTally& t) {
    if (t.tried % 100 == 0)
      std::cerr << t.tried << " configs, " << t.failed() << " failed, " << t.checkSeconds / t.tried
                << " s per config\n";
  };
  auto start = std::chrono::steady_clock::now();
  jcf::property::RunTally tally = jcf::property::runProperty(options);
  nlohmann::json report = jcf::property::tallyJson(tally, options);
  report["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report["renderer"] = context->renderer();

  std::ofstream file(out);
  file << report.dump(2) << "\n";
  if (!file) {
    std::cerr << "jcf_property_soak: cannot write " << out << "\n";
    return 2;
  }
  for (const auto& f : tally.failures)
    if (!f.shrunk.is_null()) std::cerr << jcf::property::describeFailure(f) << "\n\n";
  std::cout << tally.passed << " of " << tally.tried << " configs hold the property; "
            << tally.failed() << " failed; tally in " << out << "\n";
  return tally.failed() == 0 ? 0 : 1;
}
