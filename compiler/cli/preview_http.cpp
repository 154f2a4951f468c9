#include "cli/preview_http.h"

#include <httplib.h>

#include <atomic>
#include <chrono>

#include "cli/guarded_http_server.h"
#include "jcf/fileio/read_file.h"

namespace jcf::cli {

struct PreviewServer::Impl {
  Impl(const ServedFiles& f, PreviewState& s, std::string json)
      : files(f), state(s), sessionJson(std::move(json)) {}
  const ServedFiles& files;
  PreviewState& state;
  std::string sessionJson;
  GuardedHttpServer server{
      ConnectionLimits{HeadLimits{8192, kMaxRequestHeaderBytes, kMaxHeaderCount}}};
  int port = -1;
  std::atomic<int> streams{0};
};

namespace {

using httplib::Request;
using httplib::Response;

void refuse(Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_content(why + "\n", "text/plain; charset=utf-8");
}

// Only this server's own names: a page on another site that resolves its name to 127.0.0.1
// (DNS rebinding) sends its own Host and is refused.
bool hostAllowed(const std::string& host, int port) {
  const std::string p = ":" + std::to_string(port);
  return host == "127.0.0.1" + p || host == "localhost" + p;
}

// The announced body size; a malformed Content-Length counts as too large.
bool bodyTooLarge(const Request& req) {
  if (!req.has_header("Content-Length")) return false;
  const std::string v = req.get_header_value("Content-Length");
  if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos)
    return true;
  return std::stoul(v) > kMaxRequestBody;
}

}  // namespace

PreviewServer::PreviewServer(const ServedFiles& files, PreviewState& state, std::string sessionJson)
    : impl_(new Impl(files, state, std::move(sessionJson))) {
  Impl& m = *impl_;
  httplib::Server& s = m.server;
  s.set_payload_max_length(kMaxRequestBody);
  s.set_pre_routing_handler([&m](const Request& req, Response& res) {
    using R = httplib::Server::HandlerResponse;
    // The head's size, its header count and its one Host header were checked as it arrived.
    // Before the method: a body is refused by its announced size, before any of it is read.
    if (bodyTooLarge(req)) {
      refuse(res, 413, "request body too large");
      return R::Handled;
    }
    if (!hostAllowed(req.get_header_value("Host"), m.port)) {
      refuse(res, 403, "refused: Host must be 127.0.0.1:" + std::to_string(m.port));
      return R::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD") {
      refuse(res, 405, "only GET and HEAD");
      return R::Handled;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    return R::Unhandled;
  });

  s.Get("/session.json", [&m](const Request&, Response& res) {
    res.set_content(m.sessionJson, "application/json");
  });

  s.Get("/events", [&m](const Request&, Response& res) {
    if (m.streams.fetch_add(1) >= kMaxEventStreams) {
      m.streams.fetch_sub(1);
      refuse(res, 503, "too many open pages");
      return;
    }
    auto seen = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [&m, seen](std::size_t, httplib::DataSink& sink) {
          // A wakeup each second: a closed page fails its write and frees the thread, and
          // stop() is noticed.
          std::vector<std::string> events = m.state.eventsAfter(*seen, std::chrono::seconds(1));
          if (m.state.stopped()) {
            sink.done();
            return false;
          }
          std::string text = events.empty() ? std::string(": waiting\n\n") : std::string();
          for (const std::string& e : events) text += "data: " + e + "\n\n";
          return sink.write(text.data(), text.size());
        },
        [&m](bool) { m.streams.fetch_sub(1); });
  });

  s.Get(R"(/bundle/\d+/[^/]+)", [&m](const Request& req, Response& res) {
    auto bytes = m.state.bundle(req.path);
    if (!bytes) return refuse(res, 404, "no bundle built yet");
    res.set_content(reinterpret_cast<const char*>(bytes->data()), bytes->size(),
                    "application/octet-stream");
  });

  s.Get(".*", [&m](const Request& req, Response& res) {
    Resolved r = m.files.resolve(req.path);
    if (!r.file) return refuse(res, r.status, r.why);
    std::string bytes;
    if (std::string e = fileio::readFileLimited(
            r.file->path.string(), r.file->molecule ? kMaxMoleculeBytes : kMaxAssetBytes, bytes);
        !e.empty())
      return refuse(res, 403, "refused: " + e);
    res.body = std::move(bytes);
    res.set_header("Content-Type", r.file->contentType);
  });
}

PreviewServer::~PreviewServer() = default;

int PreviewServer::bind(int port, std::string& error) {
  Impl& m = *impl_;
  // The one address: the preview serves the designer's files to whoever can connect.
  const char* host = "127.0.0.1";
  if (port == 0) {
    m.port = m.server.bind_to_any_port(host);
  } else {
    m.port = m.server.bind_to_port(host, port) ? port : -1;
  }
  if (m.port < 0)
    error = "cannot listen on 127.0.0.1:" + std::to_string(port) + " (in use? try --port 0)";
  return m.port;
}

void PreviewServer::listen() { impl_->server.listen_after_bind(); }

void PreviewServer::stop() {
  impl_->state.stop();
  impl_->server.stop();
}

}  // namespace jcf::cli
