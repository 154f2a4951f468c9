#include "serve/guarded_http_server.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace jcf::serve {
namespace {

using Clock = std::chrono::steady_clock;

// Waits until `sock` is ready for `events` or `deadline` passes.
bool waitFor(int sock, short events, Clock::time_point deadline) {
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{sock, events, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000 * 60)));
    if (r > 0) return true;
    if (r < 0 && errno != EINTR) return false;
  }
}

std::string numericAddress(const sockaddr_storage& address, socklen_t length, int& port) {
  char host[NI_MAXHOST] = "";
  char service[NI_MAXSERV] = "";
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, service,
                    sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) != 0)
    return {};
  port = std::atoi(service);
  return host;
}

std::string peerOf(int sock, int& port) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getpeername(sock, reinterpret_cast<sockaddr*>(&address), &length) != 0) return {};
  return numericAddress(address, length, port);
}

const char* reasonPhrase(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 408:
      return "Request Timeout";
    case 414:
      return "URI Too Long";
    case 431:
      return "Request Header Fields Too Large";
    default:
      return "Service Unavailable";
  }
}

// One recv once `sock` is readable by `deadline`: its count, 0 at the peer's close, -1 on an
// error or when the deadline passes.
ssize_t receiveBy(int sock, char* into, std::size_t size, Clock::time_point deadline) {
  for (;;) {
    if (!waitFor(sock, POLLIN, deadline)) return -1;
    const ssize_t n = ::recv(sock, into, size, 0);
    if (n >= 0 || errno != EINTR) return n;
  }
}

void sendAll(int sock, const std::string& bytes, Clock::time_point deadline) {
  std::size_t sent = 0;
  while (sent < bytes.size() && waitFor(sock, POLLOUT, deadline)) {
    const ssize_t n = ::send(sock, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

// A refusal written before cpp-httplib has seen the request, then a short bounded drain so the
// client reads it instead of a reset (a flooding client may still be sending).
void refuse(int sock, int status, const std::string& why) {
  const std::string body = why + "\n";
  sendAll(sock,
          "HTTP/1.1 " + std::to_string(status) + " " + reasonPhrase(status) +
              "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
              std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body,
          Clock::now() + std::chrono::seconds(2));
  ::shutdown(sock, SHUT_WR);
  const auto until = Clock::now() + std::chrono::milliseconds(200);
  char sink[4096];
  for (std::size_t drained = 0; drained < (64u << 10);) {
    const ssize_t n = receiveBy(sock, sink, sizeof sink, until);
    if (n <= 0) break;
    drained += static_cast<std::size_t>(n);
  }
}

// The checked head (and whatever arrived after it) first, then the socket; every read ends by
// the request's deadline, each write waits at most the write timeout.
class PrereadSocketStream final : public httplib::Stream {
 public:
  PrereadSocketStream(int sock, std::string preread, Clock::time_point readDeadline,
                      std::chrono::milliseconds writeTimeout)
      : sock_(sock),
        preread_(std::move(preread)),
        readDeadline_(readDeadline),
        writeTimeout_(writeTimeout) {}

  bool is_readable() const override {
    return offset_ < preread_.size() || waitFor(sock_, POLLIN, readDeadline_);
  }
  bool is_writable() const override {
    return waitFor(sock_, POLLOUT, Clock::now() + writeTimeout_);
  }
  ssize_t read(char* ptr, size_t size) override {
    if (offset_ < preread_.size()) {
      const std::size_t n = std::min(size, preread_.size() - offset_);
      std::memcpy(ptr, preread_.data() + offset_, n);
      offset_ += n;
      return static_cast<ssize_t>(n);
    }
    return receiveBy(sock_, ptr, size, readDeadline_);
  }
  ssize_t write(const char* ptr, size_t size) override {
    for (;;) {
      if (!is_writable()) return -1;
      const ssize_t n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      return n;
    }
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = peerOf(sock_, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = numericAddress(address, length, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  int sock_;
  std::string preread_;
  std::size_t offset_ = 0;
  Clock::time_point readDeadline_;
  std::chrono::milliseconds writeTimeout_;
};

}  // namespace

GuardedHttpServer::GuardedHttpServer(ConnectionLimits limits) : limits_(limits) {
  const std::size_t workers = limits_.workers;
  new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
}

bool GuardedHttpServer::admit(const std::string& peer) {
  std::lock_guard<std::mutex> lock(mutex_);
  int& open = open_[peer];
  if (open >= limits_.perClient) return false;
  ++open;
  return true;
}

void GuardedHttpServer::release(const std::string& peer) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (--open_[peer] <= 0) open_.erase(peer);
}

bool GuardedHttpServer::serveOneRequest(socket_t sock) {
  const auto start = Clock::now();
  RequestHeadScanner scanner(limits_.head);
  HeadVerdict verdict;
  char chunk[4096];
  while (verdict.state == HeadVerdict::State::Incomplete) {
    const ssize_t n = receiveBy(sock, chunk, sizeof chunk, start + limits_.headDeadline);
    if (n == 0) return false;  // the client closed
    if (n < 0) {
      if (Clock::now() < start + limits_.headDeadline) return false;  // the connection failed
      refuse(sock, 408,
             "the request head did not arrive within " +
                 std::to_string(limits_.headDeadline.count()) + " ms");
      return false;
    }
    verdict = scanner.feed({chunk, static_cast<std::size_t>(n)});
  }
  if (verdict.state == HeadVerdict::State::Refused) {
    refuse(sock, verdict.status, verdict.why);
    return false;
  }
  PrereadSocketStream stream(sock, scanner.received(), start + limits_.requestDeadline,
                             limits_.writeTimeout);
  bool closed = false;
  return process_request(stream, /*close_connection=*/true, closed, nullptr);
}

bool GuardedHttpServer::process_and_close_socket(socket_t sock) {
  int port = 0;
  const std::string peer = peerOf(sock, port);
  bool served = false;
  if (!admit(peer)) {
    refuse(sock, 503,
           "more than " + std::to_string(limits_.perClient) + " open connections from " + peer);
  } else {
    served = serveOneRequest(sock);
    release(peer);
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return served;
}

}  // namespace jcf::serve
