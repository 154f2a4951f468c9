#include "cli/serve_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "cli/compile_step.h"
#include "cli/file_watcher.h"
#include "cli/preview_http.h"
#include "cli/preview_state.h"
#include "cli/served_files.h"
#include "jcf/budget/profile.h"

namespace jcf::cli {
namespace {

volatile std::sig_atomic_t stopRequested = 0;

extern "C" void requestStop(int) { stopRequested = 1; }

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = requestStop;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A page closing its stream mid-write must not end the server.
  std::signal(SIGPIPE, SIG_IGN);
}

struct Session {
  const ServeOptions& options;
  const CompileContext& context;
  cache::VariantCache* cache;
  PreviewState& state;
  std::size_t warningsShown = 0;
};

void compileAndPublish(Session& s, std::size_t index, std::ostream& out, std::ostream& err) {
  const std::string& file = s.options.configs[index];
  const auto start = std::chrono::steady_clock::now();
  CompileStep step = compileFile(file, s.context);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  s.state.publish(index, step, ms);
  err << formatText(step.diagnostics);
  if (step.built() && !step.bundleBytes.empty()) {
    std::size_t fromCache = 0;
    for (const auto& [name, cached] : step.compiled->programsFromCache) fromCache += cached;
    out << file << ": built in " << static_cast<long>(ms) << " ms ("
        << step.compiled->programsFromCache.size() - fromCache << " programs, " << fromCache
        << " read from the disk cache)"
        << (step.report->pass() ? "" : "; OVER budget (previewed anyway)") << "\n";
  } else {
    out << file << ": not built; the page keeps the last bundle\n";
  }
  out.flush();
  if (s.cache) {
    const std::vector<std::string> warnings = s.cache->warnings();
    for (; s.warningsShown < warnings.size(); ++s.warningsShown)
      err << "jcfc: warning: " << warnings[s.warningsShown] << "\n";
    s.cache->evictIfOverLimit();
  }
}

std::string sessionJson(const ServeOptions& options, const ServedFiles& files,
                        const budget::Profile& profile) {
  nlohmann::ordered_json configs = nlohmann::ordered_json::array();
  for (const std::string& c : options.configs) configs.push_back(c);
  return nlohmann::ordered_json{
      {"configs", configs}, {"molecules", files.moleculeUrls()}, {"profile", profile.name}}
      .dump();
}

}  // namespace

int runServe(const ServeOptions& options, std::ostream& out, std::ostream& err) {
  ServedFiles files;
  const std::string webRoot = options.webRoot.empty() ? webRootPath() : options.webRoot;
  if (std::string e = files.setWebRoot(webRoot); !e.empty()) {
    err << "jcfc serve: " << e << "\n";
    return 1;
  }
  for (const std::string& m : options.molecules)
    if (std::string e = files.addMolecule(m); !e.empty()) {
      err << "jcfc serve: " << e << "\n";
      return 2;
    }
  budget::ProfileResult profile = budget::loadProfile(profilePath(options.profile));
  if (!profile.ok()) {
    err << "jcfc serve: --profile " << options.profile << ": " << profile.error() << "\n";
    return 2;
  }
  FileWatcher watcher;
  if (std::string e = watcher.watch(options.configs); !e.empty()) {
    err << "jcfc serve: " << e << "\n";
    return 1;
  }
  std::unique_ptr<cache::VariantCache> cache = openCache(options.cache, out);
  // One builder for the whole session: an edit recompiles only the programs it changed.
  variants::ProgramBuilder builder(cache.get());
  report::CostMemo costs;
  const CompileContext context{profile.profile(), builder, costs, threadCount(options.jobs)};
  PreviewState state(options.configs);
  Session session{options, context, cache.get(), state};

  PreviewServer server(files, state, sessionJson(options, files, profile.profile()));
  std::string error;
  const int port = server.bind(options.port, error);
  if (port < 0) {
    err << "jcfc serve: " << error << "\n";
    return 1;
  }
  for (std::size_t i = 0; i < options.configs.size(); ++i) compileAndPublish(session, i, out, err);
  installStopHandlers();
  std::atomic<bool> listening{true};
  std::thread http([&server, &listening] {
    server.listen();
    listening = false;
  });
  out << "jcfc serve: http://127.0.0.1:" << port << "/ (Ctrl-C stops)" << std::endl;
  while (!stopRequested) {
    const std::set<std::string> changed =
        watcher.wait(std::chrono::milliseconds(200), std::chrono::milliseconds(30));
    for (std::size_t i = 0; i < options.configs.size(); ++i)
      if (changed.count(options.configs[i])) compileAndPublish(session, i, out, err);
  }
  // stop() before the listen loop has started would be missed: repeat until it has ended.
  while (listening) {
    server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  http.join();
  out << "jcfc serve: stopped\n";
  return 0;
}

}  // namespace jcf::cli
