#pragma once
// cpp-httplib's Server with what a hostile network needs and cpp-httplib 0.11 lacks: the request
// head read under its limits as it arrives (request_head.h), a deadline for the whole head and
// the whole request rather than per read (slowloris), and a cap on open connections per client
// address, so slow or flooding clients can neither grow memory nor take every worker.
// cpp-httplib then parses the checked head and runs the handlers as usual.

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>

#include "serve/request_head.h"

namespace jcf::serve {

struct ConnectionLimits {
  HeadLimits head;
  std::chrono::milliseconds headDeadline{5000};      // the whole head: 408 beyond
  std::chrono::milliseconds requestDeadline{10000};  // every read of the request (not replies)
  std::chrono::milliseconds writeTimeout{10000};     // each write of a reply
  // Open connections from one address: 503 beyond. A browser opens at most 6 per host.
  int perClient = 6;
  std::size_t workers = 16;  // threads; two clients at their cap still leave some free
};

class GuardedHttpServer : public httplib::Server {
 public:
  explicit GuardedHttpServer(ConnectionLimits limits = {});

 private:
  // cpp-httplib calls this on a worker thread for every accepted connection.
  bool process_and_close_socket(socket_t sock) override;
  bool serveOneRequest(socket_t sock);
  bool admit(const std::string& peer);
  void release(const std::string& peer);

  ConnectionLimits limits_;
  std::mutex mutex_;
  std::map<std::string, int> open_;  // connections per peer address
};

}  // namespace jcf::serve
