#include "serve/device_frame_time.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace jcf::serve {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxRendererChars = 200;
constexpr int kMaxSide = 8192;
constexpr int kMaxFrames = 100000;
constexpr double kMaxFrameMs = 60000;

// Printable ASCII only: the string is printed on the designer's terminal, and an escape
// sequence from the network must not reach it.
std::string printable(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, kMaxRendererChars)) out += (c >= 32 && c < 127) ? c : '?';
  return out;
}

bool integerIn(const json& j, const char* key, long long low, long long high, long long& out) {
  if (!j.contains(key) || !j[key].is_number_integer()) return false;
  out = j[key].get<long long>();
  return out >= low && out <= high;
}

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace

std::variant<DeviceFrameTime, std::string> parseDeviceFrameTime(std::string_view body,
                                                                std::size_t configCount) {
  const json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::string("the body is not a JSON object");
  DeviceFrameTime d;
  long long v = 0;
  if (!integerIn(j, "config", 0, static_cast<long long>(configCount) - 1, v))
    return "\"config\" must be a config index below " + std::to_string(configCount);
  d.config = static_cast<std::size_t>(v);
  if (!integerIn(j, "bundleVersion", 1, 1ll << 52, v))
    return std::string("\"bundleVersion\" must be the version of the bundle drawn");
  d.bundleVersion = static_cast<std::uint64_t>(v);
  if (!integerIn(j, "width", 1, kMaxSide, v)) return std::string("\"width\" must be 1 to 8192");
  d.width = static_cast<int>(v);
  if (!integerIn(j, "height", 1, kMaxSide, v)) return std::string("\"height\" must be 1 to 8192");
  d.height = static_cast<int>(v);
  if (!integerIn(j, "frames", 1, kMaxFrames, v))
    return std::string("\"frames\" must be 1 to 100000");
  d.frames = static_cast<int>(v);
  if (!j.contains("frameMs") || !j["frameMs"].is_number() ||
      !std::isfinite(j["frameMs"].get<double>()) || j["frameMs"].get<double>() <= 0 ||
      j["frameMs"].get<double>() > kMaxFrameMs)
    return std::string(
        "\"frameMs\" must be a frame time in milliseconds, above 0 and at most "
        "60000");
  d.frameMs = j["frameMs"].get<double>();
  if (!j.contains("method") || !j["method"].is_string() ||
      (j["method"] != "gpu-timer" && j["method"] != "raf-interval"))
    return std::string("\"method\" must be \"gpu-timer\" or \"raf-interval\"");
  d.method = j["method"].get<std::string>();
  if (!j.contains("renderer") || !j["renderer"].is_string())
    return std::string("\"renderer\" must be the GL renderer string");
  d.renderer = printable(j["renderer"].get<std::string>());
  return d;
}

std::string comparisonLine(const DeviceFrameTime& device, const BudgetEstimate& budget) {
  const std::string budgetFps =
      std::isfinite(budget.fps) ? fixed(budget.fps, 0) + " fps" : std::string("unbounded");
  const std::string how = device.method == "gpu-timer"
                              ? "GPU timer"
                              : "between frames, requestAnimationFrame: at most the display's rate";
  return "budget: " + budgetFps + " on " + budget.profile + " (" +
         std::to_string(budget.referenceWidth) + "x" + std::to_string(budget.referenceHeight) +
         "); this device: " + fixed(device.fps(), 1) + " fps (" + fixed(device.frameMs, 1) +
         " ms, " + how + ", median of " + std::to_string(device.frames) + " frames) at " +
         std::to_string(device.width) + "x" + std::to_string(device.height) + ", " +
         device.renderer;
}

std::string recordLine(const DeviceFrameTime& device, const BudgetEstimate& budget,
                       const std::string& utcTime) {
  nlohmann::ordered_json j{{"time", utcTime},
                           {"config", budget.configFile},
                           {"configDigest", budget.configDigest},
                           {"bundleVersion", device.bundleVersion},
                           {"profile", budget.profile},
                           {"budgetFps", std::isfinite(budget.fps) ? json(budget.fps) : json()},
                           {"budgetSize", {budget.referenceWidth, budget.referenceHeight}},
                           {"device", device.renderer},
                           {"size", {device.width, device.height}},
                           {"method", device.method},
                           {"frames", device.frames},
                           {"frameMs", device.frameMs},
                           {"fps", device.fps()}};
  return j.dump();
}

}  // namespace jcf::serve
