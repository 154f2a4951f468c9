// toJson(Bundle): a generic walk over the field lists, then the index fields resolved to names.
#include "cli/bundle_json.h"

#include <concepts>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "jcf/bundle/fields.h"

namespace jcf::cli {
namespace {

using ojson = nlohmann::ordered_json;

template <class Bytes>
std::string hex(const Bytes& bytes) {
  std::string out;
  char buffer[3];
  for (std::uint8_t b : bytes) {
    std::snprintf(buffer, sizeof buffer, "%02x", b);
    out += buffer;
  }
  return out;
}

class JsonFields {
 public:
  explicit JsonFields(ojson& out) : out_(out) {}

  template <class Fields>
  void section(const bundle::format::Tag&, Fields&& fields) {
    fields(*this);
  }

  template <class T>
  void operator()(std::string_view name, const T& value) {
    out_[std::string(name)] = toValue(value);
  }

 private:
  template <class T>
  static ojson toValue(const T& v) {
    if constexpr (bundle::BundleEnum<T>) {
      std::string_view s = bundle::spelling(v);
      return s.empty() ? ojson(static_cast<std::uint32_t>(v)) : ojson(std::string(s));
    } else if constexpr (bundle::Record<T>) {
      ojson object = ojson::object();
      JsonFields inner(object);
      bundle::visitFields(inner, v);
      return object;
    } else if constexpr (bundle::Vector<T> || bundle::FixedArray<T>) {
      if constexpr (std::same_as<typename T::value_type, std::uint8_t>) {
        return hex(v);
      } else {
        ojson array = ojson::array();
        for (const auto& e : v) array.push_back(toValue(e));
        return array;
      }
    } else {
      return ojson(v);
    }
  }

  ojson& out_;
};

// Adds `<key>Name` next to index field `key` of `object` when it names an element of `list`.
template <class List>
void nameIndex(ojson& object, const char* key, std::uint32_t index, const List& list) {
  if (index < list.size()) object[std::string(key) + "Name"] = list[index].name;
}

}  // namespace

ojson toJson(const bundle::Bundle& b) {
  ojson out = ojson::object();
  JsonFields fields(out);
  bundle::visitSections(fields, b);

  for (std::size_t i = 0; i < b.passes.size(); ++i) {
    const bundle::Pass& p = b.passes[i];
    ojson& j = out["passes"][i];
    nameIndex(j, "program", p.program, b.programs);
    nameIndex(j, "depthTarget", p.depthTarget, b.targets);
    for (std::size_t k = 0; k < p.resolves.size(); ++k) {
      nameIndex(j["resolves"][k], "source", p.resolves[k].source, b.targets);
      nameIndex(j["resolves"][k], "destination", p.resolves[k].destination, b.targets);
    }
    for (std::size_t k = 0; k < p.colorTargets.size(); ++k) {
      nameIndex(j["colorTargets"][k], "target", p.colorTargets[k].target, b.targets);
    }
    const bundle::Program* program =
        p.program < b.programs.size() ? &b.programs[p.program] : nullptr;
    for (std::size_t k = 0; k < p.inputs.size(); ++k) {
      ojson& in = j["inputs"][k];
      if (program != nullptr) nameIndex(in, "sampler", p.inputs[k].sampler, program->samplers);
      nameIndex(in, "target", p.inputs[k].target, b.targets);
    }
  }
  for (std::size_t i = 0; i < b.programs.size(); ++i) {
    const bundle::Program& p = b.programs[i];
    for (std::size_t k = 0; k < p.uniforms.size(); ++k) {
      if (p.uniforms[k].meaning == bundle::UniformMeaning::TexelSize) {
        nameIndex(out["programs"][i]["uniforms"][k], "argument", p.uniforms[k].argument, b.targets);
      }
    }
  }
  return out;
}

}  // namespace jcf::cli
