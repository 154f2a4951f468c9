#pragma once
// The limits of an HTTP request head, checked while it arrives, before cpp-httplib reads it.
// cpp-httplib 0.11 stores every header line before a handler can count them (2,000,000 lines
// took jcfc serve from 48 to 571 MB, then to std::bad_alloc) and waits on each read only for its
// read timeout (one byte every 3 s holds a worker forever), so the preview reads the head itself.

#include <cstddef>
#include <string>
#include <string_view>

namespace jcf::serve {

struct HeadLimits {
  std::size_t requestLine = 8192;   // method, target and version: 414 beyond (cpp-httplib's own)
  std::size_t headerBytes = 16384;  // every header line after the request line: 431 beyond
  std::size_t headerCount = 64;     // 431 beyond
};

struct HeadVerdict {
  enum class State { Incomplete, Complete, Refused } state = State::Incomplete;
  std::size_t end = 0;  // Complete: bytes up to and including the blank line
  int status = 0;       // Refused: the HTTP status to answer with
  std::string why;      // Refused: its one-line reason
};

// Fed the bytes as they arrive; scans each byte once, so a client trickling one byte at a time
// costs linear time. After a Complete verdict further bytes are only kept in received() (a
// body or a pipelined request); after Refused they are dropped.
class RequestHeadScanner {
 public:
  explicit RequestHeadScanner(HeadLimits limits = {}) : limits_(limits) {}
  HeadVerdict feed(std::string_view bytes);
  const std::string& received() const { return received_; }

 private:
  HeadVerdict endOfLine(std::string_view line);
  HeadVerdict refuse(int status, std::string why);

  HeadLimits limits_;
  std::string received_;
  std::size_t lineStart_ = 0;
  std::size_t headerStart_ = 0;  // 0 until the request line has ended
  std::size_t headers_ = 0;
  std::size_t hosts_ = 0;
  HeadVerdict verdict_;
};

}  // namespace jcf::serve
