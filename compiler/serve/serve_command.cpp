#include "serve/serve_command.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "jcf/budget/profile.h"
#include "serve/access_token.h"
#include "serve/device_frame_time.h"
#include "serve/file_watcher.h"
#include "serve/lan_address.h"
#include "serve/preview_http.h"
#include "serve/preview_state.h"
#include "serve/served_files.h"
#include "serve/terminal_qr.h"
#include "session/compile_step.h"

namespace jcf::serve {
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

struct ServeSession {
  const ServeOptions& options;
  const session::CompileContext& context;
  cache::VariantCache* cache;
  PreviewState& state;
  std::size_t warningsShown = 0;
};

void compileAndPublish(ServeSession& s, std::size_t index, std::ostream& out, std::ostream& err) {
  const std::string& file = s.options.configs[index];
  const auto start = std::chrono::steady_clock::now();
  session::CompileStep step = session::compileFile(file, s.context);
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
  // Relative, as every URL the page is given: behind a token they resolve under /TOKEN/.
  nlohmann::ordered_json molecules = nlohmann::ordered_json::array();
  for (const std::string& url : files.moleculeUrls()) molecules.push_back(url.substr(1));
  return nlohmann::ordered_json{
      {"configs", configs}, {"molecules", molecules}, {"profile", profile.name}}
      .dump();
}

// At most this many measurements per session: a page that posts in a loop cannot grow the
// --record file without bound.
constexpr std::size_t kMaxMeasurements = 10000;

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// The device's measurement beside the budget's estimate: printed, recorded, and sent back for
// the page to show the same line.
class FrameTimeDesk {
 public:
  FrameTimeDesk(const ServeOptions& options, const PreviewState& state, std::ostream& out,
                std::ostream& err)
      : options_(options), state_(state), out_(out), err_(err) {}

  std::pair<int, std::string> handle(const std::string& body) {
    using ojson = nlohmann::ordered_json;
    auto parsed = parseDeviceFrameTime(body, options_.configs.size());
    if (auto* why = std::get_if<std::string>(&parsed)) return {400, ojson{{"error", *why}}.dump()};
    const DeviceFrameTime& device = std::get<DeviceFrameTime>(parsed);
    const std::optional<BudgetEstimate> budget =
        state_.estimate(device.config, device.bundleVersion);
    if (!budget)
      return {409, ojson{{"error", "a newer bundle was built since; measure again"}}.dump()};
    const std::string line = comparisonLine(device, *budget);
    std::lock_guard lock(mutex_);
    if (++measurements_ > kMaxMeasurements)
      return {429, ojson{{"error", "this session has taken its 10000 measurements"}}.dump()};
    out_ << budget->configFile << ": " << line << std::endl;
    if (!options_.recordFile.empty()) {
      std::ofstream record(options_.recordFile, std::ios::app);
      record << recordLine(device, *budget, utcNow()) << "\n";
      if (!record.flush())
        err_ << "jcfc serve: warning: cannot append to --record " << options_.recordFile
             << std::endl;
    }
    return {200, ojson{{"line", line}}.dump()};
  }

 private:
  const ServeOptions& options_;
  const PreviewState& state_;
  std::ostream& out_;
  std::ostream& err_;
  std::mutex mutex_;
  std::size_t measurements_ = 0;
};

// Where the server listens and who gets in: 127.0.0.1 without a token, or with --lan one
// address behind a new token. False with `error` set when there is neither.
bool chooseAccess(const ServeOptions& options, Access& access, std::string& error) {
  if (!options.lan) return true;
  access.address = options.bindAddress.empty() ? lanAddress(error) : options.bindAddress;
  if (access.address.empty()) return false;
  access.token = newAccessToken(error);
  return !access.token.empty();
}

void announce(const Access& access, int port, std::ostream& out) {
  const std::string url = "http://" + access.address + ":" + std::to_string(port) + "/" +
                          (access.token.empty() ? "" : access.token + "/");
  if (access.token.empty()) {
    out << "jcfc serve: " << url << " (Ctrl-C stops)" << std::endl;
    return;
  }
  // The last line comes after the code: whoever reads the output knows it is whole.
  out << "jcfc serve: " << url << "\n"
      << "jcfc serve: scan the code with the phone's camera (same network):\n"
      << terminalQr(url, ::isatty(STDOUT_FILENO) == 1)
      << "jcfc serve: only requests carrying this URL's token are served; no TLS, so use a "
         "network you trust (Ctrl-C stops)"
      << std::endl;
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
  budget::ProfileResult profile = budget::loadProfile(session::profilePath(options.profile));
  if (!profile.ok()) {
    err << "jcfc serve: --profile " << options.profile << ": " << profile.error() << "\n";
    return 2;
  }
  FileWatcher watcher;
  if (std::string e = watcher.watch(options.configs); !e.empty()) {
    err << "jcfc serve: " << e << "\n";
    return 1;
  }
  std::unique_ptr<cache::VariantCache> cache = session::openCache(options.cache, out);
  // One builder for the whole session: an edit recompiles only the programs it changed.
  variants::ProgramBuilder builder(cache.get());
  report::CostMemo costs;
  const session::CompileContext context{profile.profile(), builder, costs,
                                        session::threadCount(options.jobs)};
  PreviewState state(options.configs, profile.profile());
  ServeSession live{options, context, cache.get(), state};

  Access access;
  std::string error;
  if (!chooseAccess(options, access, error)) {
    err << "jcfc serve: " << error << "\n";
    return 1;
  }
  FrameTimeDesk desk(options, state, out, err);
  PreviewServer server(files, state, sessionJson(options, files, profile.profile()), access,
                       [&desk](const std::string& body) { return desk.handle(body); });
  const int port = server.bind(options.port, error);
  if (port < 0) {
    err << "jcfc serve: " << error << "\n";
    return 1;
  }
  for (std::size_t i = 0; i < options.configs.size(); ++i) compileAndPublish(live, i, out, err);
  installStopHandlers();
  std::atomic<bool> listening{true};
  std::thread http([&server, &listening] {
    server.listen();
    listening = false;
  });
  announce(access, port, out);
  while (!stopRequested) {
    const std::set<std::string> changed =
        watcher.wait(std::chrono::milliseconds(200), std::chrono::milliseconds(30));
    for (std::size_t i = 0; i < options.configs.size(); ++i)
      if (changed.count(options.configs[i])) compileAndPublish(live, i, out, err);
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

}  // namespace jcf::serve
