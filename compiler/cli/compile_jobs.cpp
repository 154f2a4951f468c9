#include "cli/compile_jobs.h"

#include <filesystem>
#include <map>

namespace jcf::cli {
namespace {

std::string stemOf(const std::string& config) {
  std::string name = std::filesystem::path(config).filename().string();
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0)
    name.resize(name.size() - 5);
  return name;
}

}  // namespace

CompileJobs planJobs(const CompileOptions& options) {
  CompileJobs out;
  if (options.configs.size() == 1) {
    out.jobs.push_back({options.configs[0], options.output, options.reports, options.depfile});
    return out;
  }
  if (!options.depfile.empty()) {
    out.error =
        "--depfile takes one CONFIG (a depfile names one output): compile the configs "
        "in separate calls";
    return out;
  }
  std::error_code ec;
  if (std::filesystem::exists(options.output, ec) &&
      !std::filesystem::is_directory(options.output, ec)) {
    out.error = "-o " + options.output +
                " is a file; with several CONFIGs -o names a directory for their bundles";
    return out;
  }
  const std::filesystem::path dir = options.output;
  std::map<std::string, std::string> configOfStem;
  for (const std::string& config : options.configs) {
    const std::string stem = stemOf(config);
    if (auto [it, fresh] = configOfStem.emplace(stem, config); !fresh) {
      out.error = config + " and " + it->second + " would both write " + stem +
                  ".bundle: rename one, or compile them in separate calls";
      return out;
    }
    CompileJob job{config, (dir / (stem + ".bundle")).string(), {}, {}};
    for (const std::string& report : options.reports)
      job.reports.push_back(
          (dir / (stem + ".report" + std::filesystem::path(report).extension().string())).string());
    out.jobs.push_back(std::move(job));
  }
  return out;
}

}  // namespace jcf::cli
