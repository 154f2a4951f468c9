#include "serve/request_head.h"

#include <cctype>

namespace jcf::serve {
namespace {

bool isHostHeader(std::string_view line) {
  constexpr std::string_view kHost = "host:";
  if (line.size() < kHost.size()) return false;
  for (std::size_t i = 0; i < kHost.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(line[i])) != kHost[i]) return false;
  return true;
}

}  // namespace

HeadVerdict RequestHeadScanner::refuse(int status, std::string why) {
  verdict_.state = HeadVerdict::State::Refused;
  verdict_.status = status;
  verdict_.why = std::move(why);
  return verdict_;
}

// `line` excludes its "\n" and any "\r" before it.
HeadVerdict RequestHeadScanner::endOfLine(std::string_view line) {
  if (headerStart_ == 0) {
    headerStart_ = received_.size();
    return verdict_;
  }
  if (line.empty()) {
    verdict_.state = HeadVerdict::State::Complete;
    verdict_.end = received_.size();
    return verdict_;
  }
  if (++headers_ > limits_.headerCount)
    return refuse(431, "more than " + std::to_string(limits_.headerCount) + " request headers");
  // Two Host headers may name two sites; which one a check reads is then a guess.
  if (isHostHeader(line) && ++hosts_ > 1) return refuse(400, "more than one Host header");
  return verdict_;
}

HeadVerdict RequestHeadScanner::feed(std::string_view bytes) {
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (verdict_.state == HeadVerdict::State::Refused) return verdict_;
    if (verdict_.state == HeadVerdict::State::Complete) {
      received_.append(bytes.substr(i));  // a body or a pipelined request: the stream's to read
      return verdict_;
    }
    const char c = bytes[i];
    received_ += c;
    if (headerStart_ == 0 && received_.size() > limits_.requestLine)
      return refuse(414,
                    "request line longer than " + std::to_string(limits_.requestLine) + " bytes");
    if (headerStart_ != 0 && received_.size() - headerStart_ > limits_.headerBytes)
      return refuse(
          431, "request headers longer than " + std::to_string(limits_.headerBytes) + " bytes");
    if (c != '\n') continue;
    std::string_view line(received_.data() + lineStart_, received_.size() - 1 - lineStart_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lineStart_ = received_.size();
    endOfLine(line);
  }
  return verdict_;
}

}  // namespace jcf::serve
