// jcfc against the pipeline a user would otherwise script: the same variants of the four paper
// configs through Debian's command-line tools, one process per step (glslangValidator ->
// spirv-opt with the JCF's constants frozen -> spirv-cross to ESSL 300 -> glslangValidator as
// the ES check), against one `jcfc compile --no-cache` process, cold, measured side by side in
// interleaved rounds. Both one at a time (-j 1) and on every core (the peer's stage chains on N
// workers, jcfc -j N). Writes bench/results/cli_peer.json (bench/README in docs/compiler.md).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/inspect.hpp"
#include "jcf/validate.h"
#include "pipeline/parallel.h"
#include "plan/frame_plan.h"
#include "shaders/embedded_shaders.h"

extern char** environ;

namespace {

using namespace jcf;
using Clock = std::chrono::steady_clock;
using Command = std::vector<std::string>;

// Runs argv[0] (looked up in PATH) with output discarded; false on a non-zero exit.
bool runCommand(const Command& argv) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  int status = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (status != 0) return false;
  if (::waitpid(pid, &status, 0) < 0) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string specValueText(const spirv::SpecValue& value) {
  return std::visit(
      [](auto v) -> std::string {
        using T = decltype(v);
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, float>) {
          char text[32];
          std::snprintf(text, sizeof text, "%.9g", static_cast<double>(v));
          return text;
        } else {
          return std::to_string(v);
        }
      },
      value);
}

// One stage of one program as four processes, writing into `dir`.
std::vector<Command> stageChain(const variants::ProgramRequest& request, spirv::Stage stage,
                                const std::string& sourceDir, const std::string& dir) {
  const std::string& path =
      stage == spirv::Stage::Vertex ? request.vertexShader : request.fragmentShader;
  const std::string kind = stage == spirv::Stage::Vertex ? "vert" : "frag";
  // The constant ids, as a script would read them from the source's layout(constant_id = N).
  const auto source = shaders::findShaderSource(path);
  const auto words = spirv::compileToSpirv(stage, *source, path, request.defines).value;
  std::string spec;
  for (const auto& info : spirv::listSpecConstants(words))
    if (auto it = request.constants.find(info.name); it != request.constants.end())
      spec +=
          (spec.empty() ? "" : " ") + std::to_string(info.specId) + ":" + specValueText(it->second);
  const std::string base = dir + "/" + request.name + "." + kind;
  Command glslang{"glslangValidator", "-G", "--amb", "--aml", "-S", kind};
  for (const auto& [name, value] : request.defines) glslang.push_back("-D" + name + "=" + value);
  glslang.insert(glslang.end(), {sourceDir + "/" + path, "-o", base + ".spv"});
  Command opt{"spirv-opt"};
  if (!spec.empty()) opt.insert(opt.end(), {"--set-spec-const-default-value", spec});
  opt.insert(opt.end(), {"--freeze-spec-const", "-O", base + ".spv", "-o", base + ".opt.spv"});
  return {
      glslang,
      opt,
      {"spirv-cross", "--es", "--version", "300", base + ".opt.spv", "--output", base + ".essl"},
      {"glslangValidator", "-S", kind, base + ".essl"}};
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double timePeer(const std::vector<std::vector<Command>>& chains, int jobs) {
  const auto start = Clock::now();
  std::vector<char> failed(chains.size(), 0);
  pipeline::runIndexed(chains.size(), jobs, [&](std::size_t i) {
    for (const Command& c : chains[i])
      if (!runCommand(c)) {
        failed[i] = 1;
        return;
      }
  });
  const double seconds = secondsSince(start);
  if (std::count(failed.begin(), failed.end(), 1)) {
    std::cerr << "cli_peer_bench: a command-line step failed; run it by hand to see why\n";
    std::exit(1);
  }
  return seconds;
}

double timeJcfc(const std::string& jcfc, const std::string& config, const std::string& out,
                int jobs) {
  const auto start = Clock::now();
  runCommand(
      {jcfc, "compile", config, "-o", out, "--no-cache", "--quiet", "-j", std::to_string(jobs)});
  return secondsSince(start);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = JCF_SOURCE_DIR;
  std::string jcfc = root + "/build/bin/jcfc", output = root + "/bench/results/cli_peer.json";
  int rounds = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--jcfc") jcfc = argv[i + 1];
    if (a == "--out") output = argv[i + 1];
    if (a == "--rounds") rounds = std::max(1, std::atoi(argv[i + 1]));
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string work = std::filesystem::temp_directory_path() / "jcf_cli_peer_bench";
  std::filesystem::create_directories(work);

  const std::vector<std::string> names{"scientific", "education", "advertisement", "future"};
  std::map<std::string, std::vector<std::vector<Command>>> chains;
  std::map<std::string, std::size_t> programs;
  for (const auto& name : names) {
    LoadResult loaded = loadConfigFile(root + "/configs/" + name + ".json");
    if (!loaded.config) return 1;
    const plan::FramePlan plan = plan::planFrame(*loaded.config);
    programs[name] = plan.programs.size();
    for (const auto& request : plan.programs)
      for (auto stage : {spirv::Stage::Vertex, spirv::Stage::Fragment})
        chains[name].push_back(stageChain(request, stage, root + "/shader_src", work));
  }

  std::map<std::string, std::map<std::string, std::vector<double>>> times;
  for (int r = 0; r < rounds; ++r)
    for (const auto& name : names) {
      const std::string config = root + "/configs/" + name + ".json";
      times[name]["peer_j1"].push_back(timePeer(chains[name], 1));
      times[name]["jcfc_j1"].push_back(timeJcfc(jcfc, config, work + "/out.bundle", 1));
      times[name]["peer_jN"].push_back(timePeer(chains[name], cores));
      times[name]["jcfc_jN"].push_back(timeJcfc(jcfc, config, work + "/out.bundle", cores));
    }

  nlohmann::ordered_json out;
  out["machine"] = std::to_string(cores) + " cores";
  out["rounds"] = rounds;
  out["what"] =
      "median wall seconds; peer = glslangValidator, spirv-opt, spirv-cross, glslangValidator as "
      "processes per stage; jcfc = one `jcfc compile --no-cache` process (it also builds the "
      "budget report)";
  double sums[4] = {0, 0, 0, 0};
  for (const auto& name : names) {
    auto& row = out["configs"][name];
    row["programs"] = programs[name];
    row["processes"] = chains[name].size() * 4;
    int k = 0;
    for (const char* column : {"peer_j1", "jcfc_j1", "peer_jN", "jcfc_jN"}) {
      const double m = median(times[name][column]);
      row[std::string(column) + "_s"] = std::round(m * 1000) / 1000;
      sums[k++] += m;
    }
    row["ratio_j1"] =
        std::round(median(times[name]["peer_j1"]) / median(times[name]["jcfc_j1"]) * 100) / 100;
    row["ratio_jN"] =
        std::round(median(times[name]["peer_jN"]) / median(times[name]["jcfc_jN"]) * 100) / 100;
  }
  out["summed"] = {{"ratio_j1", std::round(sums[0] / sums[1] * 100) / 100},
                   {"ratio_jN", std::round(sums[2] / sums[3] * 100) / 100}};
  std::ofstream(output) << out.dump(2) << "\n";
  std::cout << out.dump(2) << "\n";
  std::filesystem::remove_all(work);
  return 0;
}
