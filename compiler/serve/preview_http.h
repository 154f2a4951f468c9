#pragma once
// The HTTP side of `jcfc serve` (cpp-httplib): the served files, the bundles, the event
// stream and the one posted thing (the device's frame time), with bounded requests. On
// 127.0.0.1 by default; with --lan on one address, every path behind the session's token.

#include <functional>
#include <memory>
#include <string>

#include "serve/preview_state.h"
#include "serve/served_files.h"

namespace jcf::serve {

// Limits of one request (docs/compiler.md "Live preview: jcfc serve"); the connection's own
// (deadlines, connections per client) are guarded_http_server.h's.
inline constexpr std::size_t kMaxRequestBody = 4096;          // a frame time: 413 beyond
inline constexpr std::size_t kMaxRequestHeaderBytes = 16384;  // all headers: 431 beyond
inline constexpr std::size_t kMaxHeaderCount = 64;            // 431 beyond
inline constexpr int kMaxEventStreams = 4;  // open pages; 503 beyond (each holds a thread)
inline constexpr std::uint64_t kMaxAssetBytes = 64ull << 20;

// Who may connect: `address` is bound; a non-empty `token` must lead every path (/TOKEN/...).
struct Access {
  std::string address = "127.0.0.1";
  std::string token;
};

// A posted frame-time body -> the reply's status and body (JSON).
using FrameTimeHandler = std::function<std::pair<int, std::string>(const std::string& body)>;

class PreviewServer {
 public:
  PreviewServer(const ServedFiles& files, PreviewState& state, std::string sessionJson,
                Access access, FrameTimeHandler onFrameTime);
  ~PreviewServer();
  PreviewServer(const PreviewServer&) = delete;
  PreviewServer& operator=(const PreviewServer&) = delete;

  // Binds the access address at `port` (0: any free port); the bound port, or -1 with `error`.
  int bind(int port, std::string& error);
  // Serves until stop(); run on its own thread.
  void listen();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jcf::serve
