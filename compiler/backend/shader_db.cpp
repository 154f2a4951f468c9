#include "backend/shader_db.h"

#include <charconv>
#include <cmath>

namespace jcf::backend {
namespace {

constexpr std::string_view kPrefix = "SHADER-DB: ";
constexpr std::string_view kShader = " shader: ";

// Where each figure of a format goes, in the order Mesa prints them.
enum class Kind { Count, Cycles, SpillsFills };
struct Field {
  std::string_view key;
  Kind kind;
  unsigned ShaderDbStage::*count = nullptr;
  double ShaderDbStage::*cycles = nullptr;
  bool optional = false;
};

using S = ShaderDbStage;
const std::vector<Field> kValhall = {
    {"inst", Kind::Count, &S::instructions},   {"cycles", Kind::Cycles, nullptr, &S::cycles},
    {"fma", Kind::Cycles, nullptr, &S::fma},   {"cvt", Kind::Cycles, nullptr, &S::cvt},
    {"sfu", Kind::Cycles, nullptr, &S::sfu},   {"v", Kind::Cycles, nullptr, &S::varying},
    {"t", Kind::Cycles, nullptr, &S::texture}, {"ls", Kind::Cycles, nullptr, &S::loadStore},
    {"quadwords", Kind::Count, &S::quadwords}, {"threads", Kind::Count, &S::threads},
    {"loops", Kind::Count, &S::loops},         {"spills:fills", Kind::SpillsFills}};
// Mesa 22.3 prints texture/vary/ldst as %f; older trees printed %u: both read as numbers.
const std::vector<Field> kBifrost = {{"inst", Kind::Count, &S::instructions},
                                     {"tuples", Kind::Count, &S::tuples},
                                     {"clauses", Kind::Count, &S::clauses},
                                     {"cycles", Kind::Cycles, nullptr, &S::cycles},
                                     {"arith", Kind::Cycles, nullptr, &S::arith},
                                     {"texture", Kind::Cycles, nullptr, &S::texture},
                                     {"vary", Kind::Cycles, nullptr, &S::varying},
                                     {"ldst", Kind::Cycles, nullptr, &S::loadStore},
                                     {"quadwords", Kind::Count, &S::quadwords},
                                     {"threads", Kind::Count, &S::threads},
                                     {"preloads", Kind::Count, nullptr, nullptr, true},
                                     {"loops", Kind::Count, &S::loops},
                                     {"spills:fills", Kind::SpillsFills}};

bool readCount(std::string_view text, unsigned& out) {
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool readCycles(std::string_view text, double& out) {
  if (text.empty() || text[0] == '-' || text[0] == '+') return false;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

std::vector<std::string_view> splitItems(std::string_view rest) {
  std::vector<std::string_view> items;
  while (true) {
    std::size_t comma = rest.find(", ");
    items.push_back(rest.substr(0, comma));
    if (comma == std::string_view::npos) return items;
    rest.remove_prefix(comma + 2);
  }
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

bool isStageName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

}  // namespace

std::string ShaderDbStage::shortStage() const {
  std::string s = stage.rfind("MESA_SHADER_", 0) == 0 ? stage.substr(12) : stage;
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

std::string ShaderDbStage::boundPipe() const {
  struct Pipe {
    const char* name;
    double value;
  };
  const std::vector<Pipe> pipes = format == ShaderDbFormat::Valhall
                                      ? std::vector<Pipe>{{"fma", fma},
                                                          {"cvt", cvt},
                                                          {"sfu", sfu},
                                                          {"texture", texture},
                                                          {"load/store", loadStore},
                                                          {"varying", varying}}
                                      : std::vector<Pipe>{{"arith", arith},
                                                          {"texture", texture},
                                                          {"load/store", loadStore},
                                                          {"varying", varying}};
  const char* name = "none";
  double best = 0;
  for (const auto& p : pipes)
    if (p.value > best) {
      best = p.value;
      name = p.name;
    }
  return name;
}

ShaderDbLineResult parseShaderDbLine(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  const std::string whole(line);
  auto fail = [&](const std::string& why) {
    return ShaderDbLineResult{why + " in " + quoted(whole)};
  };
  if (line.substr(0, kPrefix.size()) == kPrefix) line.remove_prefix(kPrefix.size());
  const std::size_t shader = line.find(kShader);
  if (shader == std::string_view::npos) return fail("no " + quoted(kShader.substr(1)));
  ShaderDbStage s;
  s.stage = std::string(line.substr(0, shader));
  if (!isStageName(s.stage))
    return fail("the stage " + quoted(s.stage) + " is not a Mesa stage name");
  std::vector<std::string_view> items = splitItems(line.substr(shader + kShader.size()));
  auto keyOf = [](std::string_view item) {
    std::size_t space = item.find(' ');
    return space == std::string_view::npos ? std::string_view() : item.substr(space + 1);
  };
  if (items.size() < 2) return fail("too few figures");
  s.format = keyOf(items[1]) == "tuples" ? ShaderDbFormat::Bifrost : ShaderDbFormat::Valhall;
  const std::vector<Field>& fields = s.format == ShaderDbFormat::Valhall ? kValhall : kBifrost;
  std::size_t next = 0;
  for (const Field& field : fields) {
    if (next == items.size()) {
      if (field.optional) continue;
      return fail("missing " + quoted(field.key) + " at the end");
    }
    const std::string_view item = items[next];
    const std::size_t space = item.find(' ');
    const std::string_view key = keyOf(item);
    if (key != field.key) {
      if (field.optional) continue;
      return fail("expected " + quoted(field.key) + " as figure " + std::to_string(next + 1) +
                  ", got " + quoted(item));
    }
    const std::string_view number = item.substr(0, space);
    ++next;
    bool read = true;
    if (field.kind == Kind::Count) {
      unsigned value = 0;
      read = readCount(number, value);
      if (field.count) s.*field.count = value;
      if (field.key == "preloads") s.preloads = value;
    } else if (field.kind == Kind::Cycles) {
      read = readCycles(number, s.*field.cycles);
    } else {
      const std::size_t colon = number.find(':');
      read = colon != std::string_view::npos && readCount(number.substr(0, colon), s.spills) &&
             readCount(number.substr(colon + 1), s.fills);
    }
    if (!read)
      return fail(quoted(number) + " is not a " +
                  (field.kind == Kind::Cycles ? "number of cycles" : "count") + " for " +
                  quoted(field.key));
  }
  if (next != items.size())
    return fail("unexpected " + quoted(items[next]) + " after the last figure");
  return {s};
}

ShaderDbOutput parseShaderDbOutput(std::string_view text) {
  ShaderDbOutput out;
  std::size_t number = 0;
  while (!text.empty()) {
    std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++number;
    if (line.substr(0, kPrefix.size()) != kPrefix) continue;
    ShaderDbLineResult r = parseShaderDbLine(line);
    if (r.ok())
      out.stages.push_back(r.stage());
    else
      out.errors.push_back("line " + std::to_string(number) + ": " + r.error());
  }
  return out;
}

}  // namespace jcf::backend
