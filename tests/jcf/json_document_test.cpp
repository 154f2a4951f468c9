#include "jcf/json_document.h"

#include <gtest/gtest.h>

namespace jcf {
namespace {

struct Parsed {
  JsonDocument doc;
  Diagnostics diags;
  bool ok = false;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.ok = parseJsonDocument(text, "t.json", p.doc, p.diags);
  return p;
}

void expectAt(const Parsed& p, const std::string& pointer, int line, int column) {
  auto it = p.doc.valuePositions.find(pointer);
  ASSERT_NE(it, p.doc.valuePositions.end()) << pointer;
  EXPECT_EQ(it->second.line, line) << pointer;
  EXPECT_EQ(it->second.column, column) << pointer;
}

TEST(JsonDocument, RecordsTheStartOfEveryKindOfValue) {
  Parsed p = parse("{\n  \"a\": 12,\n  \"b\": [true, null, -1.5e3],\n  \"c\": {\"d\": \"x\"}\n}");
  ASSERT_TRUE(p.ok);
  expectAt(p, "", 1, 1);
  expectAt(p, "/a", 2, 8);
  expectAt(p, "/b", 3, 8);
  expectAt(p, "/b/0", 3, 9);
  expectAt(p, "/b/1", 3, 15);
  expectAt(p, "/b/2", 3, 21);
  expectAt(p, "/c", 4, 8);
  expectAt(p, "/c/d", 4, 14);
  EXPECT_EQ(p.doc.keyPositions.at("/c/d").column, 9);
  EXPECT_EQ(p.doc.root["b"][2].get<double>(), -1500.0);
}

TEST(JsonDocument, StringsWithEscapedQuotesAndBackslashes) {
  Parsed p = parse(R"({"k": "a\"b\\", "m": "\\\""})");
  ASSERT_TRUE(p.ok);
  expectAt(p, "/k", 1, 7);
  expectAt(p, "/m", 1, 22);
  EXPECT_EQ(p.doc.root["k"].get<std::string>(), "a\"b\\");
}

TEST(JsonDocument, NumberAtEndOfInputAndBareScalars) {
  Parsed p = parse("  42");
  ASSERT_TRUE(p.ok);
  expectAt(p, "", 1, 3);
  Parsed q = parse("[1,22,333]");
  ASSERT_TRUE(q.ok);
  expectAt(q, "/2", 1, 7);
}

TEST(JsonDocument, ColumnsCountCodePointsNotBytes) {
  Parsed p = parse("{\"\xC3\xA9t\xC3\xA9\": 1, \"z\": 2}");  // "été"
  ASSERT_TRUE(p.ok);
  expectAt(p, "/\xC3\xA9t\xC3\xA9", 1, 9);
  expectAt(p, "/z", 1, 17);
}

// Columns on one long line are counted on from the previous value (linear, not quadratic):
// they must be the same as counting from the line start, across lines and UTF-8 too.
TEST(JsonDocument, ColumnsOnALongLineAreExact) {
  std::string text = "{\"é\": [";
  for (int i = 0; i < 20000; ++i) text += (i ? ", " : "") + std::to_string(i % 10);
  text += "],\n \"b\": [\"ü\", 7]}";
  Parsed p = parse(text);
  ASSERT_TRUE(p.ok);
  // "{"é": [" is 7 code points: the array starts at column 7, element i at 8 + 3 i.
  expectAt(p, "/\xC3\xA9", 1, 7);
  expectAt(p, "/\xC3\xA9/0", 1, 8);
  expectAt(p, "/\xC3\xA9/12345", 1, 8 + 3 * 12345);
  expectAt(p, "/\xC3\xA9/19999", 1, 8 + 3 * 19999);
  expectAt(p, "/b/1", 2, 13);
  Parsed bad = parse(text.substr(0, text.size() - 1) + ",]");
  ASSERT_FALSE(bad.ok);
  EXPECT_EQ(bad.diags.items().at(0).position.line, 2);
}

TEST(JsonDocument, PointerTokensAreEscaped) {
  Parsed p = parse(R"({"a/b": {"c~d": 1}})");
  ASSERT_TRUE(p.ok);
  expectAt(p, "/a~1b/c~0d", 1, 17);
  EXPECT_EQ(escapePointerToken("~/"), "~0~1");
}

TEST(JsonDocument, SyntaxErrorPointsAtTheOffendingCharacter) {
  Parsed p = parse("{\n  \"a\": 1,\n}");
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.diags.items().size(), 1u);
  EXPECT_EQ(p.diags.items()[0].position.line, 3);
  EXPECT_EQ(p.diags.items()[0].position.column, 1);
  EXPECT_NE(p.diags.items()[0].message.find("malformed JSON"), std::string::npos);
}

TEST(JsonDocument, DuplicateKeysAreErrorsButParsingGoesOn) {
  Parsed p = parse("{\"a\": 1, \"a\": 2, \"b\": 3}");
  EXPECT_TRUE(p.ok);
  ASSERT_EQ(p.diags.items().size(), 1u);
  EXPECT_EQ(p.diags.items()[0].pointer, "/a");
  EXPECT_EQ(p.diags.items()[0].position.column, 10);
  EXPECT_EQ(p.doc.root["b"], 3);
  expectAt(p, "/a", 1, 7);  // the first definition keeps its position
}

TEST(JsonDocument, NestingIsBounded) {
  std::string deep(kMaxNestingDepth + 1, '[');
  Parsed p = parse(deep + std::string(kMaxNestingDepth + 1, ']'));
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.diags.items().size(), 1u);
  EXPECT_NE(p.diags.items()[0].message.find("nesting deeper"), std::string::npos);
  Parsed ok = parse(std::string(kMaxNestingDepth, '[') + std::string(kMaxNestingDepth, ']'));
  EXPECT_TRUE(ok.ok);
}

TEST(JsonDocument, OversizedInputIsRejectedBeforeParsing) {
  std::string big(kMaxDocumentBytes + 1, ' ');
  Parsed p = parse(big);
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.diags.items().size(), 1u);
  EXPECT_NE(p.diags.items()[0].message.find("bytes"), std::string::npos);
}

TEST(JsonDocument, PositionOfMissingPointerFallsBackToNearestAncestor) {
  Parsed p = parse("{\n \"a\": {\"b\": 1}}");
  ASSERT_TRUE(p.ok);
  SourcePosition pos = p.doc.positionOf("/a/missing/deeper");
  EXPECT_EQ(pos.line, 2);
  EXPECT_EQ(pos.column, 7);
}

}  // namespace
}  // namespace jcf
