#include "shrink.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "jcf/validate.h"

namespace jcf::property {
namespace {

using json = nlohmann::json;

// Every way to make `config` one step simpler, coarse steps first so that most of the
// config goes away in a few predicate runs.
class Candidates {
 public:
  explicit Candidates(const json& config) : config_(config) {}

  std::vector<json> all() {
    dropArrayElements("/lights");
    dropKey("", "lights");
    dropArrayElements("/mapping/post_effects");
    dropKey("/mapping", "post_effects");
    dropKey("/mapping", "atom");
    dropKey("/mapping", "connector");
    dropArrayElements("/shaders");  // only unused ones survive validation
    dropKey("", "camera");
    forEachShader([&](const std::string& shader) { dropKey(shader, "properties"); });
    forEachShader([&](const std::string& shader) { dropAllKeys(shader + "/properties"); });
    dropAllKeys("/camera");
    forEachLight([&](const std::string& light) {
      for (const char* key :
           {"shadow", "strength", "shadow_map", "shadow_taps", "movable", "color", "intensity"})
        dropKey(light, key);
    });
    forEachShader([&](const std::string& shader) { unnestLayers(shader + "/properties/layers"); });
    simplifyNumbers("/camera");
    forEachShader([&](const std::string& shader) { simplifyNumbers(shader + "/properties"); });
    forEachLight([&](const std::string& light) { simplifyNumbers(light); });
    return std::move(out_);
  }

 private:
  const json* at(const std::string& pointer) const {
    json::json_pointer p(pointer);
    return config_.contains(p) ? &config_.at(p) : nullptr;
  }

  void emit(json candidate) {
    if (candidate != config_) out_.push_back(std::move(candidate));
  }

  void dropKey(const std::string& object, const std::string& key) {
    const json* o = at(object);
    if (!o || !o->is_object() || !o->contains(key)) return;
    json c = config_;
    c.at(json::json_pointer(object)).erase(key);
    emit(std::move(c));
  }

  void dropAllKeys(const std::string& object) {
    const json* o = at(object);
    if (!o || !o->is_object()) return;
    for (const auto& [key, value] : o->items()) dropKey(object, key);
  }

  void dropArrayElements(const std::string& array) {
    const json* a = at(array);
    if (!a || !a->is_array()) return;
    // From the back: later lights and effects are more often the extra ones.
    for (std::size_t i = a->size(); i-- > 0;) {
      json c = config_;
      c.at(json::json_pointer(array)).erase(i);
      emit(std::move(c));
    }
  }

  void forEachIndex(const std::string& array, const std::function<void(const std::string&)>& f) {
    const json* a = at(array);
    if (!a || !a->is_array()) return;
    for (std::size_t i = 0; i < a->size(); ++i) f(array + "/" + std::to_string(i));
  }
  void forEachShader(const std::function<void(const std::string&)>& f) {
    forEachIndex("/shaders", f);
  }
  void forEachLight(const std::function<void(const std::string&)>& f) {
    forEachIndex("/lights", f);
  }

  // The paper's [[a, b, c, d]] written as [a, b, c, d].
  void unnestLayers(const std::string& pointer) {
    const json* layers = at(pointer);
    if (!layers || !layers->is_array() || layers->size() != 1) return;
    json c = config_;
    c.at(json::json_pointer(pointer)) = (*layers)[0];
    emit(std::move(c));
  }

  // Every number below `pointer` (in vectors, colours and layers too) replaced by a simpler
  // one: 0 is simplest, then 1, then integers, then one decimal. Only strictly simpler values
  // are offered, so shrinking cannot cycle (0 -> 1 -> 0). Integers stay integers (the
  // validator rejects 4.0 for an integer key).
  void simplifyNumbers(const std::string& pointer) {
    const json* v = at(pointer);
    if (!v) return;
    if (v->is_object()) {
      for (const auto& [key, value] : v->items()) simplifyNumbers(pointer + "/" + key);
    } else if (v->is_array()) {
      for (std::size_t i = 0; i < v->size(); ++i)
        simplifyNumbers(pointer + "/" + std::to_string(i));
    } else if (v->is_number_integer()) {
      std::int64_t i = v->get<std::int64_t>();
      if (i != 0) replace(pointer, json(0));
      if (i != 0 && i != 1) replace(pointer, json(1));
    } else if (v->is_number_float()) {
      double d = v->get<double>();
      if (d == 0) return;
      replace(pointer, json(0.0));
      if (d == 1) return;
      replace(pointer, json(1.0));
      if (d != std::round(d)) replace(pointer, json(std::round(d)));
      double oneDecimal = std::round(d * 10) / 10;
      if (d != std::round(d) && oneDecimal != d && oneDecimal != std::round(d))
        replace(pointer, json(oneDecimal));
    }
  }

  void replace(const std::string& pointer, json value) {
    json c = config_;
    c.at(json::json_pointer(pointer)) = std::move(value);
    emit(std::move(c));
  }

  const json& config_;
  std::vector<json> out_;
};

}  // namespace

bool isValidJcf(const nlohmann::json& config) {
  return loadConfigText(config.dump(), "shrink.json").config.has_value();
}

ShrinkResult shrinkJcf(const nlohmann::json& failing, const StillFails& stillFails,
                       int maxEvaluations) {
  ShrinkResult result{failing};
  // After a step is accepted the scan goes on from the same position in the new config's
  // candidates instead of from the start: the coarser ones before it have just been tried and
  // mostly still pass, so restarting would re-run them after every step. A full pass without
  // an accepted step is the fixed point.
  std::size_t position = 0;
  std::size_t sinceLastStep = 0;
  std::vector<json> candidates = Candidates(result.config).all();
  while (!candidates.empty() && sinceLastStep < candidates.size()) {
    if (position >= candidates.size()) position = 0;
    json& candidate = candidates[position];
    ++position;
    ++sinceLastStep;
    if (!isValidJcf(candidate)) continue;
    if (result.evaluations >= maxEvaluations) {
      result.exhausted = true;
      break;
    }
    ++result.evaluations;
    if (!stillFails(candidate)) continue;
    result.config = std::move(candidate);
    ++result.steps;
    candidates = Candidates(result.config).all();
    --position;  // the candidate now at the accepted one's place is new
    sinceLastStep = 0;
  }
  return result;
}

}  // namespace jcf::property
