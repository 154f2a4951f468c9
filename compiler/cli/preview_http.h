#pragma once
// The HTTP side of `jcfc serve` (cpp-httplib): 127.0.0.1 only, GET and HEAD only, the served
// files, the bundles and the event stream, with bounded requests.

#include <memory>
#include <string>

#include "cli/preview_state.h"
#include "cli/served_files.h"

namespace jcf::cli {

// Limits of one request (docs/compiler.md "Live preview: jcfc serve"); the connection's own
// (deadlines, connections per client) are guarded_http_server.h's.
inline constexpr std::size_t kMaxRequestBody = 4096;          // nothing is posted: 413 beyond
inline constexpr std::size_t kMaxRequestHeaderBytes = 16384;  // all headers: 431 beyond
inline constexpr std::size_t kMaxHeaderCount = 64;            // 431 beyond
inline constexpr int kMaxEventStreams = 4;  // open pages; 503 beyond (each holds a thread)
inline constexpr std::uint64_t kMaxMoleculeBytes = 1ull << 30;
inline constexpr std::uint64_t kMaxAssetBytes = 64ull << 20;

class PreviewServer {
 public:
  PreviewServer(const ServedFiles& files, PreviewState& state, std::string sessionJson);
  ~PreviewServer();
  PreviewServer(const PreviewServer&) = delete;
  PreviewServer& operator=(const PreviewServer&) = delete;

  // Binds 127.0.0.1:port (0: any free port); the bound port, or -1 with `error` set.
  int bind(int port, std::string& error);
  // Serves until stop(); run on its own thread.
  void listen();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jcf::cli
