#include "essl_dataflow.h"

#include <map>
#include <regex>
#include <set>

namespace jcf::stability {
namespace {

bool isFloatType(const std::string& t) {
  return t == "float" || t.rfind("vec", 0) == 0 || t.rfind("mat", 0) == 0;
}
bool isSampler(const std::string& t) { return t.rfind("sampler", 0) == 0; }
bool isDepthSampler(const std::string& name) {
  return name.find("Depth") != std::string::npos || name.find("Shadow") != std::string::npos;
}

struct Variable {
  bool reduced = false;  // mediump or lowp
  bool source = false;   // a position source: highp input or uniform
  std::set<std::string> deps;
};

// Index of the parenthesis that closes the one at `open`.
std::size_t closing(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i;
  }
  return s.size();
}

struct Expression {
  std::set<std::string> ids;          // identifiers the value depends on
  std::set<std::string> coordinates;  // identifiers in texture coordinates
};

// Identifiers of an expression; a texture sample depends on its coordinates only when it
// samples depth ("@depth"), otherwise its value is colour whatever the coordinates.
Expression parse(const std::string& e) {
  Expression out;
  std::string rest;
  static const std::regex call(R"(\b(texture\w*)\s*\()");
  std::size_t from = 0;
  for (std::smatch m;
       std::regex_search(e.begin() + static_cast<std::ptrdiff_t>(from), e.end(), m, call);) {
    std::size_t open = from + static_cast<std::size_t>(m.position(0) + m.length(0)) - 1;
    std::size_t close = closing(e, open);
    rest += e.substr(from, static_cast<std::size_t>(m.position(0)));
    std::string args = e.substr(open + 1, close - open - 1);
    std::size_t comma = args.find(',');
    std::string sampler = args.substr(0, comma);
    Expression coord = parse(comma == std::string::npos ? "" : args.substr(comma + 1));
    out.coordinates.insert(coord.ids.begin(), coord.ids.end());
    out.coordinates.insert(coord.coordinates.begin(), coord.coordinates.end());
    if (isDepthSampler(sampler) && sampler.find("Shadow") == std::string::npos)
      out.ids.insert("@depth");
    from = close + 1;
  }
  rest += e.substr(std::min(from, e.size()));
  static const std::regex id(R"((^|[^.\w])([A-Za-z_]\w*))");
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), id); it != std::sregex_iterator();
       ++it)
    out.ids.insert((*it)[2]);
  return out;
}

bool hasComparison(const std::string& s) {
  static const std::regex relational(R"([^<>]([<>]=?)[^<>])");
  return std::regex_search(s, relational);
}

}  // namespace

std::vector<std::string> mediumpPositionValues(const std::string& source) {
  std::vector<std::string> problems;
  std::map<std::string, Variable> vars;
  bool defaultReduced = false;
  std::set<std::string> strictSinks, sinks;

  // Statements: split at ; { } (SPIRV-Cross puts one statement per line).
  std::vector<std::string> statements;
  std::string current;
  for (char c : source) {
    if (c == ';' || c == '{' || c == '}') {
      statements.push_back(current);
      current.clear();
    } else {
      current += c == '\n' ? ' ' : c;
    }
  }
  static const std::regex precision(R"(^\s*precision\s+(\w+)\s+float\s*$)");
  static const std::regex declaration(
      R"(^\s*(?:layout\s*\([^)]*\)\s*)?((?:(?:uniform|in|out|flat|centroid|const)\s+)*)(?:(highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*(?:\[\d*\])?\s*(?:=([^=].*))?$)");
  static const std::regex assignment(R"(^\s*(\w+)(?:\.\w+|\[[^\]]*\])*\s*[-+*/]?=([^=].*)$)");
  static const std::regex condition(R"(^\s*(?:else\s+)?if\s*(\(.*\))\s*$)");
  for (const std::string& st : statements) {
    std::smatch m;
    std::string rhs, target;
    if (std::regex_match(st, m, precision)) {
      defaultReduced = m[1] != "highp";
      continue;
    }
    if (std::regex_match(st, m, condition)) {
      Expression e = parse(m[1]);
      sinks.insert(e.ids.begin(), e.ids.end());
      sinks.insert(e.coordinates.begin(), e.coordinates.end());
      continue;
    }
    if (std::regex_match(st, m, declaration) && m[3] != "return" && m[3] != "precision") {
      std::string storage = m[1], qualifier = m[2], type = m[3];
      target = m[4];
      Variable& v = vars[target];
      bool floaty = isFloatType(type);
      v.reduced = isSampler(type) ? qualifier != "highp"
                  : floaty        ? (qualifier.empty() ? defaultReduced : qualifier != "highp")
                                  : false;
      bool input =
          storage.find("uniform") != std::string::npos ||
          (storage.find("in") != std::string::npos && storage.find("out") == std::string::npos);
      v.source = input && floaty && !v.reduced;
      if (isSampler(type) && isDepthSampler(target) && v.reduced)
        problems.push_back(target + ": depth sampler not declared highp");
      rhs = m.size() > 5 ? std::string(m[5]) : "";
    } else if (std::regex_match(st, m, assignment)) {
      target = m[1];
      rhs = m[2];
    } else {
      continue;
    }
    Expression e = parse(rhs);
    vars[target].deps.insert(e.ids.begin(), e.ids.end());
    sinks.insert(e.coordinates.begin(), e.coordinates.end());
    if (hasComparison(rhs)) sinks.insert(e.ids.begin(), e.ids.end());
    if (target == "gl_Position" || target == "gl_FragDepth")
      strictSinks.insert(e.ids.begin(), e.ids.end());
  }

  // Forward closure from the position sources.
  std::set<std::string> tainted{"@depth", "gl_FragCoord"};
  for (const auto& [name, v] : vars)
    if (v.source) tainted.insert(name);
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [name, v] : vars)
      if (!tainted.count(name))
        for (const auto& d : v.deps)
          if (tainted.count(d)) {
            tainted.insert(name);
            grew = true;
            break;
          }
  }
  auto backward = [&](std::set<std::string> roots) {
    std::vector<std::string> stack(roots.begin(), roots.end());
    while (!stack.empty()) {
      std::string n = stack.back();
      stack.pop_back();
      auto it = vars.find(n);
      if (it == vars.end()) continue;
      for (const auto& d : it->second.deps)
        if (roots.insert(d).second) stack.push_back(d);
    }
    return roots;
  };
  for (const auto& n : backward(strictSinks))
    if (vars.count(n) && vars[n].reduced)
      problems.push_back(n + ": mediump, flows into gl_Position/gl_FragDepth");
  for (const auto& n : backward(sinks))
    if (vars.count(n) && vars[n].reduced && tainted.count(n))
      problems.push_back(
          n + ": mediump position or depth value reaching a texture coordinate or comparison");
  return problems;
}

}  // namespace jcf::stability
