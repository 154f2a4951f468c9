#include "jcf/json_document.h"

#include <iterator>
#include <optional>
#include <vector>

namespace jcf {
namespace {

// Maps byte offsets to 1-based line and code-point column. The parser asks in increasing
// order, so the column is counted on from the previous answer when it is on the same line:
// linear in the text even for a single 4 MiB line, not quadratic.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  SourcePosition at(std::size_t offset) const {
    if (offset > text_.size()) offset = text_.size();
    auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
    std::size_t lineStart = *(it - 1);
    bool onFromLast =
        lastOffset_ >= lineStart && lastOffset_ <= offset && lastLineStart_ == lineStart;
    std::size_t from = onFromLast ? lastOffset_ : lineStart;
    int column = onFromLast ? lastColumn_ : 1;
    for (std::size_t i = from; i < offset; ++i)
      if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;  // skip UTF-8 tails
    lastOffset_ = offset;
    lastLineStart_ = lineStart;
    lastColumn_ = column;
    return {static_cast<int>(it - starts_.begin()), column};
  }

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_;
  mutable std::size_t lastOffset_ = 0, lastLineStart_ = 0;
  mutable int lastColumn_ = 1;
};

// nlohmann's lexer reads its input one character at a time; this iterator publishes how far
// it has read, which is how the SAX handler learns where each token ends.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* at = nullptr;
  const char** progress = nullptr;

  reference operator*() const { return *at; }
  CountingIterator& operator++() {
    ++at;
    *progress = at;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return at == o.at; }
  bool operator!=(const CountingIterator& o) const { return at != o.at; }
};

bool isNumberChar(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

class PositionRecordingHandler {
 public:
  using json = nlohmann::json;

  PositionRecordingHandler(std::string_view text, const std::string& fileName,
                           JsonDocument& document, Diagnostics& diagnostics,
                           const char* const& progress)
      : text_(text),
        lines_(text),
        file_(fileName),
        doc_(document),
        diags_(diagnostics),
        progress_(progress) {}

  bool null() { return value(json(nullptr), literalStart(4)); }
  bool boolean(bool v) { return value(json(v), literalStart(v ? 4 : 5)); }
  bool number_integer(json::number_integer_t v) { return value(json(v), numberStart()); }
  bool number_unsigned(json::number_unsigned_t v) { return value(json(v), numberStart()); }
  bool number_float(json::number_float_t v, const json::string_t&) {
    return value(json(v), numberStart());
  }
  bool string(json::string_t& v) { return value(json(std::move(v)), stringStart()); }
  bool binary(json::binary_t&) { return true; }  // not produced by the JSON text parser

  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    std::size_t start = stringStart();
    Frame& frame = stack_.back();
    std::string pointer = frame.pointer + "/" + escapePointerToken(k);
    if (frame.node->contains(k)) {
      SourcePosition first = doc_.keyPositions[pointer];
      diags_.add({Severity::Error, file_, lines_.at(start), pointer,
                  "duplicate key \"" + k + "\" (first defined at line " +
                      std::to_string(first.line) + ", column " + std::to_string(first.column) + ")",
                  "remove one of the two; JSON readers disagree on which one wins"});
      duplicateKey_ = true;
    } else {
      doc_.keyPositions[pointer] = lines_.at(start);
      duplicateKey_ = false;
    }
    pendingKey_ = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& lastToken,
                   const nlohmann::detail::exception& ex) {
    std::size_t offset = position > 0 ? position - 1 : 0;
    std::string message = syntaxMessage(ex.what());
    diags_.add(
        {Severity::Error, file_, lines_.at(offset), "", message, syntaxFix(message, lastToken)});
    return false;
  }

  bool abortedByLimit() const { return abortedByLimit_; }

 private:
  struct Frame {
    json* node;
    std::string pointer;
    std::size_t nextIndex = 0;
  };

  std::size_t consumed() const { return static_cast<std::size_t>(progress_ - text_.data()); }

  // Start offsets, recovered from where the lexer stopped reading (see CountingIterator).
  std::size_t literalStart(std::size_t length) const { return consumed() - length; }
  std::size_t stringStart() const {
    std::size_t q = consumed() - 1;  // the closing quote
    for (std::size_t i = q; i-- > 0;) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (i >= backslashes + 1 && text_[i - backslashes - 1] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }
  std::size_t numberStart() const {
    std::size_t end = consumed();  // the lexer read one character past the number, if any
    while (end > 0 && !isNumberChar(text_[end - 1])) --end;
    std::size_t start = end;
    while (start > 0 && isNumberChar(text_[start - 1])) --start;
    return start;
  }

  // Inserts `v` where the parser is, records its position, returns the stored node.
  json* insert(json&& v, std::size_t start, std::string& pointer) {
    json* stored = nullptr;
    if (stack_.empty()) {
      doc_.root = std::move(v);
      stored = &doc_.root;
      pointer = "";
    } else {
      Frame& frame = stack_.back();
      if (frame.node->is_array()) {
        pointer = frame.pointer + "/" + std::to_string(frame.nextIndex++);
        frame.node->push_back(std::move(v));
        stored = &frame.node->back();
      } else {
        pointer = frame.pointer + "/" + escapePointerToken(pendingKey_);
        stored = &(*frame.node)[pendingKey_];
        *stored = std::move(v);  // a duplicate key keeps the last value, as nlohmann does
      }
    }
    if (!duplicateKey_ || !doc_.valuePositions.count(pointer))
      doc_.valuePositions[pointer] = lines_.at(start);
    duplicateKey_ = false;
    return stored;
  }

  bool value(json&& v, std::size_t start) {
    std::string pointer;
    insert(std::move(v), start, pointer);
    return true;
  }

  bool open(json&& container) {
    std::size_t start = consumed() - 1;  // the '{' or '['
    if (stack_.size() >= kMaxNestingDepth) {
      diags_.add({Severity::Error, file_, lines_.at(start), "",
                  "nesting deeper than " + std::to_string(kMaxNestingDepth) + " levels",
                  "a JCF nests at most 5 levels; check for runaway brackets"});
      abortedByLimit_ = true;
      return false;
    }
    std::string pointer;
    json* node = insert(std::move(container), start, pointer);
    stack_.push_back({node, pointer});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  static std::string syntaxMessage(const std::string& what) {
    // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while
    // parsing object - unexpected '}'; expected string literal" -> the part after the location.
    std::string msg = what;
    if (msg.rfind("[json.exception", 0) == 0) msg = msg.substr(msg.find(']') + 2);
    if (msg.rfind("parse error", 0) == 0 && msg.find(": ") != std::string::npos)
      msg = msg.substr(msg.find(": ") + 2);
    return "malformed JSON: " + msg;
  }

  static std::string syntaxFix(const std::string& message, const std::string& lastToken) {
    if (message.find("number overflow") != std::string::npos)
      return "the number is too large to represent; JCF values are small (see docs/jcf.md)";
    if (message.find("ill-formed UTF-8") != std::string::npos) return "save the file as UTF-8";
    if (message.find("end of input") != std::string::npos)
      return "the file ends early; check that every { and [ is closed and every \" ends";
    if (lastToken.find('/') != std::string::npos || lastToken.find('#') != std::string::npos)
      return "JSON has no comments; remove them";
    if (lastToken.find('}') != std::string::npos || lastToken.find(']') != std::string::npos)
      return "JSON allows no comma before a closing bracket; check the end of the line before";
    if (lastToken.find('\'') != std::string::npos)
      return "JSON strings use double quotes (\"), not single quotes";
    return "check the JSON syntax near this position (quotes, commas, colons, brackets)";
  }

  std::string_view text_;
  LineIndex lines_;
  const std::string& file_;
  JsonDocument& doc_;
  Diagnostics& diags_;
  const char* const& progress_;
  std::vector<Frame> stack_;
  std::string pendingKey_;
  bool duplicateKey_ = false;
  bool abortedByLimit_ = false;
};

std::optional<SourcePosition> lookupUpwards(
    const std::unordered_map<std::string, SourcePosition>& map, std::string pointer) {
  for (;;) {
    if (auto it = map.find(pointer); it != map.end()) return it->second;
    if (pointer.empty()) return std::nullopt;
    pointer.erase(pointer.rfind('/'));
  }
}

// UTF-16 and UTF-32 from their byte-order mark or, without one, from the NUL bytes that ASCII
// text has in those encodings ("{" is 7B 00 in UTF-16LE). "" for anything else.
std::string wideEncodingOf(std::string_view text) {
  const auto byte = [&](std::size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0x100u;
  };
  if (byte(0) == 0xFF && byte(1) == 0xFE)
    return byte(2) == 0 && byte(3) == 0 ? "UTF-32 (little-endian)" : "UTF-16 (little-endian)";
  if (byte(0) == 0 && byte(1) == 0 && byte(2) == 0xFE && byte(3) == 0xFF)
    return "UTF-32 (big-endian)";
  if (byte(0) == 0xFE && byte(1) == 0xFF) return "UTF-16 (big-endian)";
  if (text.size() >= 4 && byte(0) != 0 && byte(1) == 0 && byte(2) == 0 && byte(3) == 0)
    return "UTF-32 (little-endian)";
  if (text.size() >= 4 && byte(0) == 0 && byte(1) == 0 && byte(2) == 0 && byte(3) != 0)
    return "UTF-32 (big-endian)";
  if (text.size() >= 2 && byte(0) != 0 && byte(1) == 0) return "UTF-16 (little-endian)";
  if (text.size() >= 2 && byte(0) == 0 && byte(1) != 0) return "UTF-16 (big-endian)";
  return {};
}

}  // namespace

std::string escapePointerToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

SourcePosition JsonDocument::positionOf(const std::string& pointer) const {
  return lookupUpwards(valuePositions, pointer).value_or(SourcePosition{});
}

SourcePosition JsonDocument::keyPositionOf(const std::string& pointer) const {
  if (auto it = keyPositions.find(pointer); it != keyPositions.end()) return it->second;
  return positionOf(pointer);
}

bool parseJsonDocument(std::string_view text, const std::string& fileName, JsonDocument& document,
                       Diagnostics& diagnostics) {
  document = JsonDocument{};
  if (const std::string encoding = wideEncodingOf(text); !encoding.empty()) {
    diagnostics.add({Severity::Error,
                     fileName,
                     {1, 1},
                     "",
                     "the file is encoded as " + encoding + "; a JCF must be UTF-8",
                     "save it as UTF-8 (an editor's \"Save with encoding\", or `iconv -f " +
                         encoding.substr(0, 6) + " -t UTF-8 " + fileName + " > utf8.json`)"});
    return false;
  }
  if (text.size() > kMaxDocumentBytes) {
    diagnostics.add({Severity::Error,
                     fileName,
                     {1, 1},
                     "",
                     "file is " + std::to_string(text.size()) + " bytes, more than the " +
                         std::to_string(kMaxDocumentBytes) + " a JCF may have",
                     "is this the right file? A JCF is a few kilobytes of JSON"});
    return false;
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    // nlohmann's lexer takes a NUL for the end of the input, so "{...}\0anything" would parse.
    diagnostics.add({Severity::Error, fileName, LineIndex(text).at(nul), "",
                     "a NUL byte; a JCF is one JSON document and nothing after it",
                     "remove this byte and everything after the document's closing }"});
    return false;
  }
  const char* progress = text.data();
  PositionRecordingHandler handler(text, fileName, document, diagnostics, progress);
  CountingIterator first{text.data(), &progress};
  CountingIterator last{text.data() + text.size(), &progress};
  bool ok = nlohmann::json::sax_parse(first, last, &handler, nlohmann::json::input_format_t::json,
                                      /*strict=*/true);
  if (!ok && !handler.abortedByLimit() && !diagnostics.hasErrors())
    diagnostics.add({Severity::Error, fileName, {1, 1}, "", "malformed JSON", ""});
  return ok;
}

}  // namespace jcf
