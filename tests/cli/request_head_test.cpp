// The request head's limits, checked as bytes arrive (compiler/serve/request_head.h): what jcfc
// serve refuses before cpp-httplib stores anything, and that a trickled head reads the same.
#include "serve/request_head.h"

#include <gtest/gtest.h>

#include <string>

namespace jcf::serve {
namespace {

using State = HeadVerdict::State;

HeadVerdict feedByteByByte(RequestHeadScanner& scanner, const std::string& bytes) {
  HeadVerdict v;
  for (char c : bytes) v = scanner.feed(std::string(1, c));
  return v;
}

TEST(RequestHead, ACompleteHeadEndsAtTheBlankLineAndKeepsWhatFollows) {
  const std::string head = "GET /app.js HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nAccept: */*\r\n\r\n";
  RequestHeadScanner scanner;
  const HeadVerdict v = scanner.feed(head + "BODY");
  EXPECT_EQ(v.state, State::Complete);
  EXPECT_EQ(v.end, head.size());
  EXPECT_EQ(scanner.received(), head + "BODY");

  RequestHeadScanner trickled;
  const HeadVerdict t = feedByteByByte(trickled, head);
  EXPECT_EQ(t.state, State::Complete);
  EXPECT_EQ(t.end, head.size());
}

TEST(RequestHead, BareLineFeedsEndLinesToo) {
  RequestHeadScanner scanner;
  EXPECT_EQ(scanner.feed("GET / HTTP/1.1\nHost: a\n\n").state, State::Complete);
}

TEST(RequestHead, AnIncompleteHeadWaits) {
  RequestHeadScanner scanner;
  EXPECT_EQ(scanner.feed("GET / HTTP/1.1\r\nHost: a\r\nX-Slow: aaa").state, State::Incomplete);
}

TEST(RequestHead, TheRequestLineIsBounded) {
  RequestHeadScanner scanner;
  const HeadVerdict v = scanner.feed("GET /" + std::string(9000, 'a'));
  EXPECT_EQ(v.state, State::Refused);
  EXPECT_EQ(v.status, 414);
  EXPECT_LE(scanner.received().size(), 8193u) << "stops storing at the limit";
  RequestHeadScanner atLimit;
  const std::string line = "GET /" + std::string(8192 - 5 - 10, 'a') + " HTTP/1.1\n";
  EXPECT_EQ(line.size(), 8192u);
  EXPECT_EQ(atLimit.feed(line + "\n").state, State::Complete);
}

TEST(RequestHead, HeaderCountIsBounded) {
  std::string head = "GET / HTTP/1.1\r\nHost: a\r\n";
  for (int i = 0; i < 63; ++i) head += "X-H" + std::to_string(i) + ": v\r\n";
  RequestHeadScanner sixtyFour;
  EXPECT_EQ(sixtyFour.feed(head + "\r\n").state, State::Complete);
  RequestHeadScanner sixtyFive;
  const HeadVerdict v = sixtyFive.feed(head + "X-Last: v\r\n\r\n");
  EXPECT_EQ(v.state, State::Refused);
  EXPECT_EQ(v.status, 431);
  EXPECT_EQ(v.why, "more than 64 request headers");
}

// The flood: header bytes are refused once they pass the limit, however they arrive, and
// nothing more is stored.
TEST(RequestHead, HeaderBytesAreBoundedWhileTheyArrive) {
  RequestHeadScanner scanner;
  HeadVerdict v = scanner.feed("GET / HTTP/1.1\r\n");
  const std::string line = "X-Flood: " + std::string(500, 'f') + "\r\n";
  for (int i = 0; i < 10000 && v.state == State::Incomplete; ++i) v = scanner.feed(line);
  EXPECT_EQ(v.state, State::Refused);
  EXPECT_EQ(v.status, 431);
  EXPECT_EQ(v.why, "request headers longer than 16384 bytes");
  const std::size_t stored = scanner.received().size();
  EXPECT_LE(stored, 16u + 16385u);
  scanner.feed(std::string(1 << 20, 'x'));
  EXPECT_EQ(scanner.received().size(), stored);
}

TEST(RequestHead, OneHostHeaderOnly) {
  RequestHeadScanner scanner;
  const HeadVerdict v = scanner.feed("GET / HTTP/1.1\r\nHost: 127.0.0.1:1\r\nHOST: evil\r\n\r\n");
  EXPECT_EQ(v.state, State::Refused);
  EXPECT_EQ(v.status, 400);
  EXPECT_EQ(v.why, "more than one Host header");
  RequestHeadScanner lookalike;
  EXPECT_EQ(lookalike.feed("GET / HTTP/1.1\r\nHost: a\r\nX-Host: b\r\nHostname: c\r\n\r\n").state,
            State::Complete);
}

}  // namespace
}  // namespace jcf::serve
