#include "serve/preview_http.h"

#include <httplib.h>

#include <atomic>
#include <chrono>

#include "jcf/fileio/read_file.h"
#include "jcf/molecule/compact.hpp"
#include "serve/access_token.h"
#include "serve/guarded_http_server.h"

namespace jcf::serve {

struct PreviewServer::Impl {
  Impl(const ServedFiles& f, PreviewState& s, std::string json, Access a, FrameTimeHandler h)
      : files(f),
        state(s),
        sessionJson(std::move(json)),
        access(std::move(a)),
        prefix(access.token.empty() ? "" : "/" + access.token),
        onFrameTime(std::move(h)) {}
  const ServedFiles& files;
  PreviewState& state;
  std::string sessionJson;
  Access access;
  std::string prefix;  // "" or "/TOKEN": what every served path starts with
  FrameTimeHandler onFrameTime;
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
// (DNS rebinding) sends its own Host and is refused. With --lan, the address of the URL.
bool hostAllowed(const std::string& host, const Access& access, int port) {
  const std::string p = ":" + std::to_string(port);
  if (!access.token.empty()) return host == access.address + p;
  return host == "127.0.0.1" + p || host == "localhost" + p;
}

// The molecule file as the page reads it: what the native readers parsed, compact.
void sendCompactMolecule(const std::filesystem::path& file, Response& res) {
  const molecule::ReadResult read = molecule::readMolecule(file.string());
  if (!read.molecule) return refuse(res, 422, read.error);
  const std::vector<std::uint8_t> bytes = molecule::encodeCompact(*read.molecule);
  res.set_content(reinterpret_cast<const char*>(bytes.data()), bytes.size(),
                  "application/octet-stream");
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

PreviewServer::PreviewServer(const ServedFiles& files, PreviewState& state, std::string sessionJson,
                             Access access, FrameTimeHandler onFrameTime)
    : impl_(new Impl(files, state, std::move(sessionJson), std::move(access),
                     std::move(onFrameTime))) {
  Impl& m = *impl_;
  httplib::Server& s = m.server;
  s.set_payload_max_length(kMaxRequestBody);
  s.set_pre_routing_handler([&m](const Request& req, Response& res) {
    using R = httplib::Server::HandlerResponse;
    // The head's size, its header count and its one Host header were checked as it arrived.
    // The token first: without it, every path and method gets the same 403 and nothing else.
    if (!m.prefix.empty() && !pathCarriesToken(req.path, m.access.token)) {
      refuse(res, 403, "refused: open the URL jcfc serve printed (it carries the token)");
      return R::Handled;
    }
    // Before the method: a body is refused by its announced size, before any of it is read.
    if (bodyTooLarge(req)) {
      refuse(res, 413, "request body too large");
      return R::Handled;
    }
    if (!hostAllowed(req.get_header_value("Host"), m.access, m.port)) {
      refuse(res, 403,
             "refused: Host must be " +
                 (m.prefix.empty() ? std::string("127.0.0.1") : m.access.address) + ":" +
                 std::to_string(m.port));
      return R::Handled;
    }
    // A page of another site may send requests here with the right Host (the browser sends the
    // real one); its Origin gives it away.
    if (req.has_header("Origin") &&
        req.get_header_value("Origin") != "http://" + req.get_header_value("Host")) {
      refuse(res, 403, "refused: a request from a page of another origin");
      return R::Handled;
    }
    const bool frameTimePost = req.method == "POST" && req.path == m.prefix + "/frame-time";
    if (req.method != "GET" && req.method != "HEAD" && !frameTimePost) {
      refuse(res, 405, "only GET and HEAD (and POST of frame-time)");
      return R::Handled;
    }
    // JSON only: a cross-site form or text/plain post needs no preflight, this type does.
    if (frameTimePost && req.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
      refuse(res, 415, "POST frame-time takes Content-Type: application/json");
      return R::Handled;
    }
    if (req.path == m.prefix) {  // "/TOKEN": the page's relative URLs need the slash
      res.status = 303;
      res.set_header("Location", m.prefix + "/");
      return R::Handled;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    return R::Unhandled;
  });

  const std::string& p = m.prefix;
  s.Get(p + "/session.json", [&m](const Request&, Response& res) {
    res.set_content(m.sessionJson, "application/json");
  });

  s.Get(p + "/events", [&m](const Request&, Response& res) {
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

  s.Post(p + "/frame-time", [&m](const Request& req, Response& res) {
    auto [status, body] = m.onFrameTime(req.body);
    res.status = status;
    res.set_content(body, "application/json");
  });

  s.Get(p + R"(/bundle/\d+/[^/]+)", [&m](const Request& req, Response& res) {
    auto bytes = m.state.bundle(req.path.substr(m.prefix.size()));
    if (!bytes) return refuse(res, 404, "no bundle built yet");
    res.set_content(reinterpret_cast<const char*>(bytes->data()), bytes->size(),
                    "application/octet-stream");
  });

  s.Get(".*", [&m](const Request& req, Response& res) {
    Resolved r = m.files.resolve(req.path.substr(m.prefix.size()));
    if (!r.file) return refuse(res, r.status, r.why);
    if (r.file->molecule) return sendCompactMolecule(r.file->path, res);
    std::string bytes;
    if (std::string e = fileio::readFileLimited(r.file->path.string(), kMaxAssetBytes, bytes);
        !e.empty())
      return refuse(res, 403, "refused: " + e);
    res.body = std::move(bytes);
    res.set_header("Content-Type", r.file->contentType);
  });
}

PreviewServer::~PreviewServer() = default;

int PreviewServer::bind(int port, std::string& error) {
  Impl& m = *impl_;
  // One address: the preview serves the designer's files to whoever can connect.
  const char* host = m.access.address.c_str();
  if (port == 0) {
    m.port = m.server.bind_to_any_port(host);
  } else {
    m.port = m.server.bind_to_port(host, port) ? port : -1;
  }
  if (m.port < 0)
    error = "cannot listen on " + m.access.address + ":" + std::to_string(port) +
            " (in use, or not this machine's address? try --port 0)";
  return m.port;
}

void PreviewServer::listen() { impl_->server.listen_after_bind(); }

void PreviewServer::stop() {
  impl_->state.stop();
  impl_->server.stop();
}

}  // namespace jcf::serve
